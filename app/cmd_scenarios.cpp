// divesim scenarios: what ships in assets/scenarios, one line each (and whether it loads).
#include <algorithm>
#include <iostream>
#include <vector>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "common/input_error.hpp"
#include "common/paths.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/shipped_scenarios.hpp"

namespace divesim::app {
namespace {

void list_scenarios() {
  const std::filesystem::path dir = common::data_path("assets/scenarios");
  const std::vector<std::filesystem::path> files = scenario::shipped_scenarios();
  std::size_t width = 0;
  for (const auto& f : files) width = std::max(width, f.stem().string().size());

  bool all_valid = true;
  for (const auto& f : files) {
    std::string line;
    try {
      const scenario::Scenario s = scenario::load_scenario(f);
      line = s.description;
    } catch (const common::InputError& e) {
      all_valid = false;
      line = "INVALID: " + e.messages().front();
    }
    const std::string name = f.stem().string();
    std::cout << name << std::string(width - name.size() + 2, ' ') << line << "\n";
  }
  std::cout << "(" << files.size() << " in " << dir.string() << "; run one with `divesim run NAME -o DIR`)\n";
  if (!all_valid) throw Exit(kExitFailure);
}

}  // namespace

void register_scenarios(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scenarios", "List the shipped scenarios with one line each");
  cmd->callback(list_scenarios);
}

}  // namespace divesim::app
