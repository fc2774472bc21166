// Scenario files (docs/scenario-format.md): load, validate, and write back resolved.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"

namespace divesim::scenario {

// Parses and validates; throws InputError listing the first errors of the scenario (and of its
// vehicle file), each with file:line:column, the dotted key and what was expected.
Scenario load_scenario(const std::filesystem::path& path);

// The same from text; display_name names it in messages, base_dir resolves the vehicle path.
Scenario parse_scenario(std::string_view text, const std::string& display_name,
                        const std::filesystem::path& base_dir);

// Every value resolved (defaults written out, vehicle path absolute), in the file's keys and units,
// with angles written so that they reload to the same radians: load_scenario of this text gives back
// the same Scenario, and so the same run. Written beside the results for provenance.
std::string scenario_to_toml(const Scenario& scenario);

}  // namespace divesim::scenario
