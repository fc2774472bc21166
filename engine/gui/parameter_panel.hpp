// The active controller's tunable parameters, generated from Controller::parameters() (names, units,
// ranges, descriptions): a slider over the valid range and a field for exact entry per parameter, so
// every registered controller gets its panel without any code of its own.
#pragma once

#include <optional>
#include <string>

namespace divesim::control {
class Controller;
}

namespace divesim::gui {

struct ParameterEdit {
  std::string name;
  double value;
};

// Draws inside the current ImGui window; returns the edit the user made this frame, if any (the caller
// applies it through LiveSession so it is recorded in the scenario).
std::optional<ParameterEdit> draw_parameter_panel(const control::Controller& controller);

// The slider's range for a parameter: its valid range, or around the value where a bound is infinite.
struct SliderRange {
  double lo, hi;
  bool logarithmic;
};
SliderRange slider_range(double min, double max, double value);

}  // namespace divesim::gui
