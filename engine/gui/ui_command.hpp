// What the panels ask for, in the script's own terms (a verb and its arguments), so a click and a
// script line run through the same code in GuiApp::execute.
#pragma once

#include <string>
#include <vector>

#include "gui/gui_script.hpp"

namespace divesim::gui {

struct UiCommand {
  Verb verb;
  std::vector<std::string> args;
};

// Shortest round-trip text of a number, for UiCommand arguments.
std::string number_text(double value);

}  // namespace divesim::gui
