// A dock panel whose content scrolls when the dock is smaller than it, so that no panel forces the window to grow.
#pragma once

class QVBoxLayout;
class QWidget;

namespace symskel::gui {

/// Puts a frameless scroll area filling `panel` and returns the layout of the scrolled content (6 px margins and
/// spacing), which the panel fills.
QVBoxLayout* scrollingContent(QWidget* panel);

}  // namespace symskel::gui
