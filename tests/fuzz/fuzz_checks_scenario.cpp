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

std::string resolve_scenario(std::string_view text) {
  return scenario::scenario_to_toml(scenario::parse_scenario(text, "fuzz.toml", scenario_dir()));
}

void check_scenario(std::string_view text) {
  check_scenario_with(text, resolve_scenario);
}

void check_scenario_with(std::string_view text, const ResolveScenario& resolve) {
  std::string resolved;
  try {
    resolved = resolve(text);
  } catch (const common::InputError&) {
    return;  // refused with a located message: the wanted outcome for bad input
  }
  // The resolved copy is what `divesim run` writes for provenance: it must load, to the same text.
  std::string again;
  try {
    again = resolve(resolved);
  } catch (const common::InputError&) {
    throw Finding{"an accepted scenario's resolved copy is refused"};
  }
  if (again != resolved) throw Finding{"an accepted scenario's resolved copy reloads differently"};
}

}  // namespace divesim::fuzz
