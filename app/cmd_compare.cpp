// divesim compare SCENARIO --controllers a,b,c -o DIR: the same closed-loop scenario once per
// controller; DIR/<controller>/ gets telemetry.csv, metrics.json and scenario.toml, and a table
// of the step-response figures goes to stdout. The scenario's tuning parameters belong to its own
// controller (a "gamma" of one MRAC is not another's); the others run with their defaults. Its
// nominal-model parameters (M_uw, BG_B, ...) describe what the controllers are told about the
// vehicle, so they carry over to every controller that has them.
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/metrics_report.hpp"
#include "app/simulate.hpp"
#include "common/atomic_file.hpp"
#include "common/suggest.hpp"
#include "control/registry.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"

namespace divesim::app {
namespace {

struct CompareOptions {
  std::string scenario;
  std::vector<std::string> controllers;
  std::string output;
};

std::string last_part(const std::string& name) {
  return name.substr(name.rfind('.') + 1);
}

// The nominal-model values of `params` (matched by the last part of the name, so "inner.BG_B"
// feeds "BG_B"), mapped onto the parameters of controller `name` that have the same meaning.
std::map<std::string, double> carried_model_parameters(const std::map<std::string, double>& params,
                                                       const std::string& name,
                                                       const std::filesystem::path& rule_base) {
  const auto model_names = sim::nominal_model_parameters(model::VehicleParams{});
  std::map<std::string, double> model_values;
  for (const auto& [key, value] : params)
    if (model_names.contains(last_part(key))) model_values[last_part(key)] = value;
  std::map<std::string, double> out;
  if (model_values.empty()) return out;
  const auto probe = control::create_controller(name, {}, control::ControllerFiles{rule_base});
  for (const auto& info : probe->parameters())
    if (const auto it = model_values.find(last_part(info.name)); it != model_values.end())
      out[info.name] = it->second;
  return out;
}

// The scenario for one controller, checked the way load_scenario checks [control].
scenario::Scenario scenario_for(const scenario::Scenario& base, const std::string& name) {
  std::vector<std::string> names;
  const control::ControllerDescription* found = nullptr;
  const auto registered = control::registered_controllers();
  for (const auto& d : registered) {
    names.push_back(d.name);
    if (d.name == name) found = &d;
  }
  if (!found) {
    const std::string message = "unknown controller '" + name + "'" + common::did_you_mean(name, names);
    bad_input("compare", message + " (`divesim controllers` lists them)");
  }
  if (found->role == control::ControllerRole::DepthOuter)
    bad_input("compare",
              "'" + name + "' only turns depth into a pitch command; compare a cascade such as fuzzy_mrac");
  if (found->role == control::ControllerRole::Pitch && base.reference.pitch.empty())
    bad_input("compare", "'" + name + "' is a pitch loop and the scenario has no [[reference.pitch]]");
  if (found->role != control::ControllerRole::Pitch && base.reference.depth.empty())
    bad_input("compare", "'" + name + "' is a depth controller and the scenario has no [[reference.depth]]");
  scenario::Scenario s = base;
  if (s.control->controller != name) {
    s.control->controller = name;
    s.control->params = carried_model_parameters(base.control->params, name, base.control->rule_base);
  }
  return s;
}

void compare(const CompareOptions& opt) {
  install_interrupt_handlers();
  const scenario::Scenario base = scenario::load_scenario(resolve_scenario(opt.scenario));
  if (!base.control)
    bad_input("compare",
              base.source.string() + " is open loop: compare needs a [control] and a [reference] section");
  if (opt.controllers.empty()) bad_input("compare", "--controllers needs at least one name");
  std::vector<scenario::Scenario> runs;
  for (const auto& name : opt.controllers) runs.push_back(scenario_for(base, name));
  const std::filesystem::path dir = output_dir(opt.output, base.name);
  try {
    common::ensure_writable_directory(dir);
    for (const auto& name : opt.controllers) common::ensure_writable_directory(dir / name);
  } catch (const common::OutputError& e) {
    bad_input("compare", e.what());
  }

  std::cout << "scenario " << base.name << ": " << base.description << "\n";
  if (!base.control->params.empty())
    std::cout << "(its tuning parameters apply to " << base.control->controller
              << " only; the others run with their defaults; nominal-model parameters carry over)\n";
  std::vector<ComparisonRow> rows;
  bool all_complete = true;
  for (const auto& s : runs) {
    const std::string& name = s.control->controller;
    std::cerr << "running " << name << " ...\n";
    sim::Simulation simulation(s);
    const SimulatedRun result = simulate(simulation, name, false);
    const telemetry::RunMetrics metrics = sim::write_run_output(dir / name, s, result.telemetry);
    if (result.stop_signal != 0) {
      std::cerr << "divesim compare: " << name << " " << result.telemetry.stop_reason
                << "\n(its telemetry.csv holds the samples up to then and is marked complete: false)\n";
      throw Exit(kExitInterrupted);
    }
    if (result.status == sim::RunStatus::Failed) {
      std::cerr << "divesim compare: " << name << " stopped early: " << result.telemetry.stop_reason << "\n";
      all_complete = false;
    }
    rows.push_back({metrics, result.wall_s});
  }
  std::cout << comparison_table(rows);
  std::cout << "outputs in " << dir.string() << "/<controller>/{telemetry.csv,metrics.json,scenario.toml}\n";
  if (!all_complete) throw Exit(kExitIncomplete);
}

}  // namespace

void register_compare(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run one closed-loop scenario with several controllers; print their step-response figures");
  cmd->add_option("scenario", opt->scenario, "closed-loop scenario file, or the name of a shipped one")
      ->required();
  cmd->add_option("-c,--controllers", opt->controllers,
                  "comma-separated controller names (see `divesim controllers`)")
      ->required()
      ->delimiter(',');
  cmd->add_option("-o,--output", opt->output,
                  "output directory, one sub-directory per controller (default: out/<scenario name>)");
  cmd->callback([opt] { compare(*opt); });
}

}  // namespace divesim::app
