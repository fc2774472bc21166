#include "telemetry_diff.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/number_format.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "tolerance.hpp"

namespace divesim::snapshot {

std::vector<std::string> telemetry_columns(const telemetry::Telemetry& telemetry) {
  std::vector<std::string> columns = telemetry::telemetry_fixed_columns();
  columns.insert(columns.end(), telemetry.signal_names.begin(), telemetry.signal_names.end());
  return columns;
}

std::vector<double> sample_values(const telemetry::Sample& s) {
  // The order of sim::telemetry_fixed_columns().
  std::vector<double> values{s.t,      s.x,         s.y,         s.z,          s.roll,   s.pitch,
                             s.yaw,    s.u,         s.v,         s.w,          s.p,      s.q,
                             s.r,      s.stern_cmd, s.stern,     s.rudder_cmd, s.rudder, s.thrust_cmd,
                             s.thrust, s.depth_ref, s.pitch_cmd, s.speed_ref};
  values.insert(values.end(), s.signals.begin(), s.signals.end());
  return values;
}

namespace {

void compare_identity(const telemetry::Telemetry& e, const telemetry::Telemetry& a,
                      std::vector<std::string>& out) {
  if (e.scenario != a.scenario)
    out.push_back("scenario: expected '" + e.scenario + "', got '" + a.scenario + "'");
  if (e.controller != a.controller) {
    out.push_back("controller: expected '" + e.controller + "', got '" + a.controller + "'");
  }
  if (e.gains != a.gains) {
    for (const auto& [name, value] : e.gains) {
      const auto it = a.gains.find(name);
      if (it == a.gains.end()) {
        out.push_back("gain " + name + ": expected " + common::format_number(value) + ", missing");
      } else if (!(it->second == value)) {
        out.push_back("gain " + name + ": expected " + common::format_number(value) + ", got " +
                      common::format_number(it->second));
      }
    }
    for (const auto& [name, value] : a.gains) {
      if (!e.gains.count(name))
        out.push_back("gain " + name + ": not in the golden, got " + common::format_number(value));
    }
  }
  if (e.complete != a.complete) {
    out.push_back(std::string("complete: expected ") + (e.complete ? "true" : "false") + ", got " +
                  (a.complete ? "true" : "false") + (a.complete ? "" : " (" + a.stop_reason + ")"));
  }
  if (telemetry_columns(e) != telemetry_columns(a)) {
    std::string exp, act;
    for (const auto& c : e.signal_names) exp += " " + c;
    for (const auto& c : a.signal_names) act += " " + c;
    out.push_back("signal columns: expected [" + exp + " ], got [" + act + " ]");
  }
  if (e.samples.size() != a.samples.size()) {
    out.push_back("golden samples: expected " + std::to_string(e.samples.size()) + ", got " +
                  std::to_string(a.samples.size()));
  }
}

}  // namespace

TelemetryDiff compare_telemetry(const telemetry::Telemetry& expected, const telemetry::Telemetry& actual) {
  TelemetryDiff diff;
  compare_identity(expected, actual, diff.structural);
  // A changed gain or an early stop still gets its values compared (that shows what the change did);
  // other columns or another sample count leave nothing to line up.
  if (telemetry_columns(expected) != telemetry_columns(actual) ||
      expected.samples.size() != actual.samples.size()) {
    return diff;
  }

  const std::vector<std::string> columns = telemetry_columns(expected);
  std::vector<Tolerance> tolerances;
  for (const auto& c : columns) tolerances.push_back(telemetry_tolerance(c));
  std::vector<ColumnWorst> worst(columns.size());
  for (std::size_t i = 0; i < expected.samples.size(); ++i) {
    const auto e = sample_values(expected.samples[i]);
    const auto a = sample_values(actual.samples[i]);
    if (e.size() != a.size()) {
      diff.structural.push_back("sample at t = " + common::format_number(expected.samples[i].t) + " has " +
                                std::to_string(a.size()) + " values, expected " + std::to_string(e.size()));
      return diff;
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (tolerances[c].accepts(e[c], a[c])) continue;
      const double bound = tolerances[c].bound(e[c]);
      diff.mismatches.push_back({expected.samples[i].t, columns[c], e[c], a[c], bound});
      const double excess = std::isfinite(e[c] - a[c]) ? std::fabs(a[c] - e[c]) / bound
                                                       : std::numeric_limits<double>::infinity();
      ColumnWorst& w = worst[c];
      w.column = columns[c];
      if (w.violations++ == 0 || excess > w.worst_excess) {
        w = {columns[c], w.violations, excess, expected.samples[i].t, e[c], a[c], bound};
      }
    }
  }
  for (const auto& w : worst) {
    if (w.violations > 0) diff.columns.push_back(w);
  }
  return diff;
}

std::string TelemetryDiff::summary() const {
  std::ostringstream o;
  for (const auto& s : structural) o << "  " << s << "\n";
  if (!mismatches.empty())
    o << "  " << mismatches.size() << " values outside their tolerance, worst per column:\n";
  // The first columns say enough; the diff CSV has every value.
  constexpr std::size_t kColumnsShown = 12;
  for (std::size_t i = 0; i < columns.size() && i < kColumnsShown; ++i) {
    const ColumnWorst& w = columns[i];
    o << "    " << w.column << ": " << w.violations << " samples; worst at t = " << common::format_number(w.t)
      << " s: expected " << common::format_number(w.expected) << ", got " << common::format_number(w.actual)
      << " (|diff| " << common::format_number(std::fabs(w.actual - w.expected)) << " > bound "
      << common::format_number(w.bound) << ")\n";
  }
  if (columns.size() > kColumnsShown) {
    o << "    ... and " << columns.size() - kColumnsShown << " more columns (all in the diff file)\n";
  }
  return o.str();
}

std::string TelemetryDiff::csv() const {
  std::ostringstream o;
  o << "t_s,column,expected,actual,abs_diff,bound\n";
  for (const auto& m : mismatches) {
    o << common::format_number(m.t) << "," << m.column << "," << common::format_number(m.expected) << ","
      << common::format_number(m.actual) << "," << common::format_number(std::fabs(m.actual - m.expected))
      << "," << common::format_number(m.bound) << "\n";
  }
  return o.str();
}

}  // namespace divesim::snapshot
