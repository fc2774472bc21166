// The active controller's tunable parameters, generated from Controller::parameters() (names, units,
// ranges, descriptions, kinds): a checkbox for a flag, otherwise a slider over the valid range (whole steps
// for an integer) and a field for exact entry, so every registered controller gets its panel without any
// code of its own.
#pragma once

#include <optional>
#include <string>

#include "control/controller.hpp"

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

// What a slider position means for a parameter of this kind: an integer moves in whole steps, a flag is
// off (0) below one half and on (1) from there.
double snap_to_kind(control::ParamKind kind, double value);

}  // namespace divesim::gui
