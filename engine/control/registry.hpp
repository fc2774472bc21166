// Controllers are created by name from a scenario (UUV Simulator's model registry idea).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.hpp"

namespace divesim::control {

struct ControllerDescription {
  std::string name;     // e.g. "fuzzy_mrac"
  std::string summary;  // one line, for `divesim controllers` and --help
};

// Every registered controller, sorted by name.
std::vector<ControllerDescription> registered_controllers();

// Creates the controller and applies params (by name, through Controller::set). Throws
// std::invalid_argument naming the unknown controller (with the closest registered name) or the
// offending parameter and its valid range.
ControllerPtr create_controller(std::string_view name, const std::map<std::string, double>& params = {});

}  // namespace divesim::control
