// What each fuzz target checks, shared by the libFuzzer programs (tests/fuzz/fuzz_*.cpp) and the
// regression test that replays every saved crash and every seed (tests/robustness). A check
// returns normally for any input the reader handles correctly: refused with sim::InputError, or
// accepted and then surviving a write-and-reread round trip unchanged. Anything else (another
// exception type, a round trip that changes the data, a sanitizer report) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "model/vehicle_params.hpp"

namespace divesim::fuzz {

// Scenario text parsed with parse_scenario (vehicle paths resolved against assets/scenarios);
// an accepted scenario must reload from scenario_to_toml to the same resolved text.
void check_scenario(std::string_view text);
// Vehicle file text (written to a private temporary file: load_vehicle reads paths); an accepted
// vehicle must have a positive-definite mass matrix and finite coefficients.
void check_vehicle(std::string_view text);
// Telemetry CSV text parsed with parse_telemetry_csv; an accepted file must be written back
// byte for byte as the canonical form of what was read, and reread to the same text.
void check_telemetry(std::string_view text);

// The same checks on a reader passed in (each throws common::InputError for what it refuses), so
// tests/robustness can show that every check fails for a reader that misbehaves; the checks above
// pass the real readers below.
using ResolveScenario = std::function<std::string(std::string_view text)>;  // parse, write resolved TOML
using LoadVehicle = std::function<model::VehicleParams(const std::filesystem::path&)>;
// Parse, then write back as CSV; std::invalid_argument when what was read cannot be written.
using RewriteTelemetry = std::function<std::string(std::string_view text)>;
void check_scenario_with(std::string_view text, const ResolveScenario& resolve);
void check_vehicle_with(std::string_view text, const LoadVehicle& load);
void check_telemetry_with(std::string_view text, const RewriteTelemetry& rewrite);
std::string resolve_scenario(std::string_view text);
std::string rewrite_telemetry(std::string_view text);

// Thrown when a check finds an input that was accepted but misbehaves.
struct Finding {
  const char* what;
};

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace divesim::fuzz
