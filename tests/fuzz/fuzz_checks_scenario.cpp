// The scenario check: needs divesim_sim (scenario sections, controllers, plants).
#include <filesystem>
#include <string>

#include "common/input_error.hpp"
#include "common/paths.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "scenario/scenario_file.hpp"

namespace divesim::fuzz {
namespace {

// Shipped scenarios name their vehicle as "vehicles/infante.toml"; fuzzed ones resolve the same way.
const std::filesystem::path& scenario_dir() {
  static const std::filesystem::path dir = common::data_path("assets/scenarios");
  return dir;
}

}  // namespace

scenario::Scenario parse_scenario(std::string_view text) {
  return scenario::parse_scenario(text, "fuzz.toml", scenario_dir());
}

void check_scenario(std::string_view text) {
  check_scenario_with(text, static_cast<scenario::Scenario (*)(std::string_view)>(parse_scenario),
                      scenario::scenario_to_toml);
}

void check_scenario_with(std::string_view text, const ParseScenario& parse, const WriteScenario& write) {
  scenario::Scenario first;
  try {
    first = parse(text);
  } catch (const common::InputError&) {
    return;  // refused with a located message: the wanted outcome for bad input
  }
  // The resolved copy is what `divesim run` writes for provenance: it must load to the same
  // Scenario, member by member (a value the writer drops or rounds reloads as something else).
  const std::string resolved = write(first);
  scenario::Scenario second;
  try {
    second = parse(resolved);
  } catch (const common::InputError& e) {
    throw Finding{std::string("an accepted scenario's resolved copy is refused: ") + e.what()};
  }
  if (const std::string diff = scenario_difference(first, second); !diff.empty())
    throw Finding{"an accepted scenario's resolved copy reloads differently: " + diff};
  if (write(second) != resolved) throw Finding{"an accepted scenario's resolved copy is written differently"};
}

}  // namespace divesim::fuzz
