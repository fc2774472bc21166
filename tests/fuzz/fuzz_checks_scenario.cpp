// The scenario check: needs divesim_sim (scenario sections, controllers, plants).
#include <filesystem>
#include <string>

#include "fuzz/fuzz_checks.hpp"
#include "sim/input_error.hpp"
#include "sim/paths.hpp"
#include "sim/scenario_file.hpp"

namespace divesim::fuzz {
namespace {

// Shipped scenarios name their vehicle as "vehicles/infante.toml"; fuzzed ones resolve the same way.
const std::filesystem::path& scenario_dir() {
  static const std::filesystem::path dir = sim::data_path("assets/scenarios");
  return dir;
}

}  // namespace

void check_scenario(std::string_view text) {
  std::string resolved;
  try {
    resolved = sim::scenario_to_toml(sim::parse_scenario(text, "fuzz.toml", scenario_dir()));
  } catch (const sim::InputError&) {
    return;  // refused with a located message: the wanted outcome for bad input
  }
  // The resolved copy is what `divesim run` writes for provenance: it must load, to the same text.
  std::string again;
  try {
    again = sim::scenario_to_toml(sim::parse_scenario(resolved, "fuzz.toml", scenario_dir()));
  } catch (const sim::InputError&) {
    throw Finding{"an accepted scenario's resolved copy is refused"};
  }
  if (again != resolved) throw Finding{"an accepted scenario's resolved copy reloads differently"};
}

}  // namespace divesim::fuzz
