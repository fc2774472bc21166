// telemetry.csv: one row per Sample, self-describing columns with units, every number in shortest
// round-trip form (a rerun compares byte for byte; reading gives back the same doubles). Leading
// "# key: value" lines carry the run's metadata; tools that know CSV can skip them
// (pandas: read_csv(path, comment='#')).
//
//   # divesim telemetry 1
//   # scenario: stern_plus40
//   # controller: open_loop
//   # gain <name>: <value>        (one line per controller parameter)
//   # complete: true
//   # stop_reason: <text>          (only when complete is false)
//   t_s,x_m,y_m,z_m,roll_rad,...,speed_ref_m_s,[propeller_cmd_rpm,propeller_rpm,]<signal names>
// The two propeller columns are written only for vehicles with a propeller commanded in rpm
// (Telemetry::propeller); a file without them reads back with propeller = false.
//   0,0,0,20,0,...
#pragma once

#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "telemetry/telemetry.hpp"

namespace divesim::telemetry {

// A column of the file and the Sample member it holds.
struct SampleColumn {
  const char* name;
  double Sample::*member;
};
// The fixed columns and the propeller columns with their members, in file order.
std::span<const SampleColumn> telemetry_sample_columns();
std::span<const SampleColumn> telemetry_sample_propeller_columns();

// The fixed columns, in file order (the controller's signals follow them).
const std::vector<std::string>& telemetry_fixed_columns();
// The propeller columns, in file order, after the fixed ones when Telemetry::propeller is set.
const std::vector<std::string>& telemetry_propeller_columns();

// Throws std::invalid_argument when a signal name or a metadata value cannot be written unambiguously
// (empty, a comma, a quote or a line break; a signal named like a fixed column).
void write_telemetry_csv(const Telemetry& telemetry, std::ostream& out);
// Atomically (sim::AtomicFile). Throws OutputError on I/O failure.
void write_telemetry_csv(const Telemetry& telemetry, const std::filesystem::path& path);

// Throws InputError with file:line:column for anything that is not a telemetry file this version
// wrote: unknown header or metadata, wrong field counts, non-numbers, time not increasing.
Telemetry read_telemetry_csv(const std::filesystem::path& path);
Telemetry parse_telemetry_csv(std::string_view text, const std::string& display_name);

}  // namespace divesim::telemetry
