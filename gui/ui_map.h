// A test hook for driving the studio from outside with a real mouse and keyboard (tests/gui/scenarios, xdotool
// under Xvfb): with SYMSKEL_STUDIO_UI_MAP=FILE in the environment the studio rewrites FILE (JSON, atomically)
// every few hundred milliseconds with the screen rectangles of its named widgets and a summary of its state
// (inputs, result, selection, the 3D view's legend and point card, completion), so that a script can find what
// to click and check what happened without reading pixels alone.
#pragma once

#include <QString>

namespace symskel::gui {

class Document;
class MainWindow;

/// Starts writing the map to `path` (nothing if empty) for as long as `window` lives.
void startUiMap(const QString& path, MainWindow* window, Document* doc);

}  // namespace symskel::gui
