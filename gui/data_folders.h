// Where the studio finds its data at run time: next to the executable, as the Debian package installs it
// (<prefix>/bin/symskel-studio, <prefix>/share/symskel/{samples,translations}) and as the build tree mirrors it
// (build/gui/symskel-studio, build/share/symskel/: gui/CMakeLists.txt). No build or source path is compiled in, so
// an installed studio uses only what was installed with it.
#pragma once

#include <QString>

namespace symskel::gui {

/// `<executable's folder>/../share/symskel/NAME`, e.g. "samples" or "translations" (it may not exist).
[[nodiscard]] QString sharedDataFolder(const QString& name);

}  // namespace symskel::gui
