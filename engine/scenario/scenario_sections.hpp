// One parse/write pair per scenario section, each in its own sim/scenario_<section>.cpp, so that a
// new section ([control], [reference], [environment], ...) is one new file plus one line in
// scenario_file.cpp. parse_* reads and range-checks its own keys (errors go to the document's
// Diagnostics); checks that span sections live in scenario_file.cpp. write_* emits the resolved
// values in the same keys and units, so the written file loads back to the same Scenario.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"
#include "scenario/toml_reader.hpp"
#include "scenario/toml_writer.hpp"

namespace divesim::scenario::sections {

// [vehicle]: file (relative to the scenario's directory, else to assets/) and overrides. Loads the
// vehicle file; its errors are appended to diag.
VehicleConfig parse_vehicle(TableReader section, const std::filesystem::path& scenario_dir,
                            common::Diagnostics& diag);
void write_vehicle(const VehicleConfig& vehicle, TomlWriter& out);

// [physics]: plant, step and rates (the rates' divisibility is checked here).
PhysicsConfig parse_physics(TableReader section);
void write_physics(const PhysicsConfig& physics, TomlWriter& out);

// [initial]: position, attitude, body velocity and rates at t = 0.
InitialState parse_initial(TableReader section);
void write_initial(const InitialState& initial, TomlWriter& out);

// [actuators.stern], [actuators.rudder], [actuators.thrust].
ActuatorsConfig parse_actuators(TableReader section);
void write_actuators(const ActuatorsConfig& actuators, TomlWriter& out);

// [[schedule]]: open-loop commands. control_tick is filled in by the caller once the rates are known.
std::vector<ScheduleEntry> parse_schedule(const std::vector<TableReader>& entries);
void write_schedule(const std::vector<ScheduleEntry>& schedule, TomlWriter& out);

// [control]: controller, rate, parameters (checked against the controller's own list), speed hold.
// Absent section: nullopt (open loop). The rate's divisibility is checked in scenario_file.cpp.
std::optional<ControlConfig> parse_control(TableReader section, const std::filesystem::path& scenario_dir);
void write_control(const std::optional<ControlConfig>& control, TomlWriter& out);
// Checks between [control], [reference], [physics] and [[schedule]]; derives the controller's
// control_ticks_per_update. timing_ok: the rates and duration parsed cleanly.
void check_closed_loop(Scenario& s, TableReader root, const std::vector<TableReader>& schedule_readers,
                       bool timing_ok);

// [reference]: speed, [[reference.depth]] and [[reference.pitch]] profiles.
ReferenceConfig parse_reference(TableReader section);
void write_reference(const ReferenceConfig& reference, TomlWriter& out);
// Depth points as [[table]] entries of t_s, depth_m and (when set) rate_m_s: the scenario's
// [[reference.depth]] and a sweep plan's [[manoeuvre.depth]].
void write_depth_points(const std::vector<DepthPoint>& points, std::string_view table, TomlWriter& out);

}  // namespace divesim::scenario::sections
