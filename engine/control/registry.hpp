// Controllers are created by name from a scenario (UUV Simulator's model registry idea).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.hpp"

namespace divesim::control {

// Which loop a controller closes, i.e. which reference it follows and which output it fills.
enum class ControllerRole {
  Pitch,       // follows Reference::theta, commands the stern plane (an inner loop)
  Depth,       // follows the depth reference, commands the stern plane (complete depth control)
  DepthOuter,  // follows the depth reference, outputs only a pitch command (needs an inner loop)
};

struct ControllerDescription {
  std::string name;     // e.g. "fuzzy_mrac"
  std::string summary;  // one line, for `divesim controllers` and --help
  ControllerRole role = ControllerRole::Depth;
};

// Every registered controller, sorted by name.
std::vector<ControllerDescription> registered_controllers();

// Creates the controller and applies params (by name, through Controller::set). Throws
// std::invalid_argument naming the unknown controller (with the closest registered name) or the
// offending parameter and its valid range.
ControllerPtr create_controller(std::string_view name, const std::map<std::string, double>& params = {});

// Files a controller reads; empty members mean the shipped defaults.
struct ControllerFiles {
  std::filesystem::path
      fuzzy_rule_base;  // FLL file of the fuzzy loops (default assets/fuzzy/depth_fuzzy.fll)
};

// As above, with the controllers' data files given (e.g. a scenario's own rule base).
ControllerPtr create_controller(std::string_view name, const std::map<std::string, double>& params,
                                const ControllerFiles& files);

}  // namespace divesim::control
