#include "control/registry.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "common/paths.hpp"
#include "common/suggest.hpp"
#include "control/backstepping.hpp"
#include "control/backstepping_adaptive.hpp"
#include "control/cascade.hpp"
#include "control/fuzzy_depth.hpp"
#include "control/mrac_lyapunov.hpp"
#include "control/mrac_mit.hpp"
#include "control/pid_depth.hpp"
#include "control/pitch_pid.hpp"

namespace divesim::control {
namespace {

struct Entry {
  const char* name;
  const char* summary;
  ControllerRole role;
  std::function<ControllerPtr(const ControllerFiles&)> make;
};

std::filesystem::path rule_base(const ControllerFiles& files) {
  return files.fuzzy_rule_base.empty() ? common::data_path(FuzzyDepth::kDefaultRuleBase)
                                       : files.fuzzy_rule_base;
}

ControllerPtr fuzzy_over(std::string name, ControllerPtr inner, const ControllerFiles& files) {
  return std::make_unique<Cascade>(std::move(name), std::make_unique<FuzzyDepth>(rule_base(files)),
                                   std::move(inner));
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table{
      {"backstepping",
       "command-filtered Lyapunov backstepping depth controller, corrected gains (model.md 3c)",
       ControllerRole::Depth, [](const ControllerFiles&) { return std::make_unique<Backstepping>(); }},
      {"backstepping_adaptive", "backstepping with adapted pitch model and projection (model.md 3c)",
       ControllerRole::Depth,
       [](const ControllerFiles&) { return std::make_unique<AdaptiveBackstepping>(); }},
      {"backstepping_thesis", "backstepping with the thesis' C1 = 1.61 as k_z: shows its depth limit cycle",
       ControllerRole::Depth,
       [](const ControllerFiles&) {
         BacksteppingGains thesis;
         thesis.k_z = 1.61;
         return std::make_unique<Backstepping>("backstepping_thesis", thesis);
       }},
      {"fuzzy", "Mamdani fuzzy depth loop (Table 3.2, FLL rule base): pitch command only, for cascades",
       ControllerRole::DepthOuter,
       [](const ControllerFiles& f) { return std::make_unique<FuzzyDepth>(rule_base(f)); }},
      {"fuzzy_mrac", "the thesis' cascade: fuzzy depth loop over normalised-MIT MRAC pitch loop",
       ControllerRole::Depth,
       [](const ControllerFiles& f) {
         return fuzzy_over("fuzzy_mrac", std::make_unique<MitMrac>("mrac_normalised", MitRule::Normalised),
                           f);
       }},
      {"fuzzy_mrac_lyapunov", "fuzzy depth loop over Lyapunov-rule MRAC pitch loop", ControllerRole::Depth,
       [](const ControllerFiles& f) {
         return fuzzy_over("fuzzy_mrac_lyapunov", std::make_unique<LyapunovMrac>(), f);
       }},
      {"fuzzy_mrac_mit", "fuzzy depth loop over plain MIT-rule MRAC pitch loop (amplitude-sensitive)",
       ControllerRole::Depth,
       [](const ControllerFiles& f) {
         return fuzzy_over("fuzzy_mrac_mit", std::make_unique<MitMrac>("mrac_mit", MitRule::Plain), f);
       }},
      {"fuzzy_pid", "fuzzy depth loop over the non-adaptive PID pitch loop (baseline for fuzzy_mrac)",
       ControllerRole::Depth,
       [](const ControllerFiles& f) { return fuzzy_over("fuzzy_pid", std::make_unique<PitchPid>(), f); }},
      {"mrac_lyapunov", "Lyapunov-rule MRAC pitch loop, P from A_m'P + PA_m = -I (model.md 3a)",
       ControllerRole::Pitch, [](const ControllerFiles&) { return std::make_unique<LyapunovMrac>(); }},
      {"mrac_mit", "MIT-rule MRAC pitch loop, corrected thesis eqs. 3.8-3.16 (model.md 3a)",
       ControllerRole::Pitch,
       [](const ControllerFiles&) { return std::make_unique<MitMrac>("mrac_mit", MitRule::Plain); }},
      {"mrac_normalised", "normalised MIT-rule MRAC pitch loop, amplitude-insensitive (model.md 3a)",
       ControllerRole::Pitch,
       [](const ControllerFiles&) {
         return std::make_unique<MitMrac>("mrac_normalised", MitRule::Normalised);
       }},
      {"pid", "cascade PID depth autopilot: prefilter, PI depth, PID pitch + feed-forward (model.md 3d)",
       ControllerRole::Depth, [](const ControllerFiles&) { return std::make_unique<PidDepth>(); }},
      {"pitch_pid", "PID pitch loop with hydrostatic feed-forward and gain schedule (inner loop of pid)",
       ControllerRole::Pitch, [](const ControllerFiles&) { return std::make_unique<PitchPid>(); }},
  };
  return table;
}

}  // namespace

std::vector<ControllerDescription> registered_controllers() {
  std::vector<ControllerDescription> out;
  for (const auto& e : entries()) out.push_back({e.name, e.summary, e.role});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

ControllerPtr create_controller(std::string_view name, const std::map<std::string, double>& params) {
  return create_controller(name, params, ControllerFiles{});
}

ControllerPtr create_controller(std::string_view name, const std::map<std::string, double>& params,
                                const ControllerFiles& files) {
  const auto& table = entries();
  const auto it = std::find_if(table.begin(), table.end(), [&](const Entry& e) { return e.name == name; });
  if (it == table.end()) {
    std::vector<std::string> names;
    for (const auto& e : table) names.emplace_back(e.name);
    throw std::invalid_argument("unknown controller '" + std::string(name) + "'" +
                                common::did_you_mean(name, names) + " (`divesim controllers` lists them)");
  }
  ControllerPtr controller = it->make(files);
  for (const auto& [param, value] : params) controller->set(param, value);
  controller->reset();  // initial values given as parameters take effect now
  return controller;
}

}  // namespace divesim::control
