// What each fuzz target checks, shared by the libFuzzer programs (tests/fuzz/fuzz_*.cpp) and the
// regression test that replays every corpus file and every saved crash (tests/robustness). A check
// returns normally for any input the reader handles correctly: refused with common::InputError, or
// accepted and then keeping what its reader promises. Anything else (another exception type, a
// broken promise, a sanitizer report, a timeout) is a finding.
//
// Equality of what was read is the structs' own operator== (defaulted: every member, doubles with
// ==). A double read from a file cannot be NaN or -0: the reader refuses non-finite numbers and adds
// 0.0 to every float (scenario/toml_reader.cpp), so == is bitwise equality on them; the one NaN the
// structs hold, GaussMarkovParams::initial "not given", compares equal to itself by its own ==.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"
#include "scenario/vehicle_file.hpp"

namespace divesim::sim {
class Simulation;
}

namespace divesim::fuzz {

// Scenario text parsed with parse_scenario (vehicle paths resolved against assets/scenarios). An
// accepted scenario s must load back from scenario_to_toml(s) to a Scenario equal to s, member by
// member, and to the same text again.
void check_scenario(std::string_view text);
// Vehicle file text of either family (written to a private temporary file: the readers take paths).
// An accepted vehicle keeps what its model promises: a finite, symmetric positive-definite mass
// matrix, a positive finite carrier mass and inertia, finite accelerations and wrenches at a few
// states (rest, cruise, manoeuvring in a current, astern); and vehicle_to_toml of it reads back to
// an equal VehicleDescription.
void check_vehicle(std::string_view text);
// Telemetry CSV text parsed with parse_telemetry_csv; an accepted file must be written back
// byte for byte as the canonical form of what was read, and reread to the same text.
void check_telemetry(std::string_view text);
// Scenario text run through the simulation for a bounded time (bound_for_fuzzing). The run must
// finish or stop early with a located reason (Telemetry::stop_reason naming the time, what
// `divesim run` reports with exit status 3), with a finite state and applied actuators in every
// sample and finite commands in every sample but the last of a stopped run (a non-finite command
// stops the run a physics tick later, "non-finite state at t = ...", and is recorded); never throw,
// crash or hang.
void check_sim(std::string_view text);

// How far check_sim runs an accepted scenario: at most this much simulated time and this many
// physics steps (whole control ticks), with the costly sizes of the sea clamped. Returns false for
// a scenario whose one control tick is already longer (not run).
inline constexpr double kSimMaxTime = 5.0;          // [s]
inline constexpr std::int64_t kSimMaxSteps = 1000;  // physics steps
inline constexpr int kSimMaxWaveComponents = 32;    // irregular sea components
inline constexpr int kSimMaxHullStations = 20;      // strip-model stations
bool bound_for_fuzzing(scenario::Scenario& s);

// The same checks on readers and writers passed in (each reader throws common::InputError for what
// it refuses), so tests/robustness can show that every check fails for one that misbehaves; the
// checks above pass the real ones.
using ParseScenario = std::function<scenario::Scenario(std::string_view text)>;
using WriteScenario = std::function<std::string(const scenario::Scenario&)>;
using LoadVehicle = std::function<scenario::VehicleDescription(const std::filesystem::path&)>;
using WriteVehicle = std::function<std::string(const scenario::VehicleDescription&)>;
// Parse, then write back as CSV; std::invalid_argument when what was read cannot be written.
using RewriteTelemetry = std::function<std::string(std::string_view text)>;
void check_scenario_with(std::string_view text, const ParseScenario& parse, const WriteScenario& write);
void check_vehicle_with(std::string_view text, const LoadVehicle& load, const WriteVehicle& write);
void check_telemetry_with(std::string_view text, const RewriteTelemetry& rewrite);
// The simulation check on a simulation made for the bounded scenario (e.g. with its own command source).
using MakeSimulation = std::function<std::unique_ptr<sim::Simulation>(const scenario::Scenario&)>;
void check_sim_with(std::string_view text, const MakeSimulation& make);
scenario::Scenario parse_scenario(std::string_view text);  // as check_scenario reads it
std::string rewrite_telemetry(std::string_view text);

// The first member (dotted name) in which two scenarios or two vehicles differ; "" when equal.
std::string scenario_difference(const scenario::Scenario& a, const scenario::Scenario& b);
std::string vehicle_difference(const scenario::VehicleDescription& a, const scenario::VehicleDescription& b);

// Thrown when a check finds an input that was accepted but misbehaves.
struct Finding {
  std::string what;
};

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace divesim::fuzz
