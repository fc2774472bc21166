#include "metrics_table.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/number_format.hpp"
#include "tolerance.hpp"

namespace divesim::snapshot {
namespace {

void add_step(MetricsTable& t, const std::string& prefix, const telemetry::StepResponse& s,
              const std::string& unit) {
  t.emplace_back(prefix + "_step_time_s", s.step_time);
  t.emplace_back(prefix + "_initial_" + unit, s.initial);
  t.emplace_back(prefix + "_target_" + unit, s.target);
  t.emplace_back(prefix + "_rise_time_s", s.rise_time);
  t.emplace_back(prefix + "_settling_5pct_time_s", s.settling_time_5);
  t.emplace_back(prefix + "_settling_2pct_time_s", s.settling_time_2);
  t.emplace_back(prefix + "_overshoot_pct", s.overshoot);
  t.emplace_back(prefix + "_steady_state_error_" + unit, s.steady_state_error);
  t.emplace_back(prefix + "_iae_" + unit + "_s", s.iae);
  t.emplace_back(prefix + "_rms_error_" + unit, s.rms_error);
  t.emplace_back(prefix + "_max_error_" + unit, s.max_error);
}

}  // namespace

MetricsTable metrics_table(const telemetry::RunMetrics& m) {
  // Built from a list, not emplaced into an empty vector: GCC 12 warns falsely (-Wnull-dereference) about
  // the first reallocation once this file is compiled together with others (unity build).
  MetricsTable t{{"complete", m.complete ? 1.0 : 0.0}, {"duration_s", m.duration}};
  if (m.depth) add_step(t, "depth", *m.depth, "m");
  if (m.pitch) add_step(t, "pitch", *m.pitch, "rad");
  t.emplace_back("pitch_min_rad", m.pitch_min);
  t.emplace_back("pitch_max_rad", m.pitch_max);
  t.emplace_back("pitch_excursion_rad", m.pitch_excursion);
  t.emplace_back("stern_travel_rad", m.stern_travel);
  t.emplace_back("stern_saturated_time_s", m.stern_time_saturated);
  t.emplace_back("stern_saturated_fraction", m.stern_saturated_fraction);
  t.emplace_back("final_depth_m", m.final_depth);
  t.emplace_back("final_pitch_rad", m.final_pitch);
  t.emplace_back("final_speed_m_s", m.final_speed);
  return t;
}

std::string metrics_csv(const MetricsTable& table) {
  std::string text = "metric,value\n";
  for (const auto& [name, value] : table) text += name + "," + common::format_number(value) + "\n";
  return text;
}

MetricsTable read_metrics_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::string line;
  MetricsTable table;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    if (number == 1) {
      if (line != "metric,value") throw std::runtime_error(where + "expected the header 'metric,value'");
      continue;
    }
    const auto comma = line.find(',');
    const auto value =
        comma == std::string::npos ? std::nullopt : common::parse_number(line.substr(comma + 1));
    if (!value || comma == 0) throw std::runtime_error(where + "expected 'name,number', got '" + line + "'");
    table.emplace_back(line.substr(0, comma), *value);
  }
  return table;
}

MetricsDiff compare_metrics(const MetricsTable& expected, const MetricsTable& actual) {
  MetricsDiff diff;
  const std::map<std::string, double> got(actual.begin(), actual.end());
  for (const auto& [name, e] : expected) {
    const auto it = got.find(name);
    if (it == got.end()) {
      diff.problems.push_back(name + ": expected " + common::format_number(e) + ", not computed");
      continue;
    }
    const Tolerance tol = metric_tolerance(name);
    if (!tol.accepts(e, it->second)) {
      diff.problems.push_back(name + ": expected " + common::format_number(e) + ", got " +
                              common::format_number(it->second) + " (|diff| " +
                              common::format_number(std::fabs(it->second - e)) + ", bound " +
                              common::format_number(tol.bound(e)) + ")");
    }
  }
  const std::map<std::string, double> want(expected.begin(), expected.end());
  for (const auto& [name, a] : actual) {
    if (!want.count(name))
      diff.problems.push_back(name + ": not in the golden, got " + common::format_number(a));
  }
  return diff;
}

std::string MetricsDiff::summary() const {
  std::ostringstream o;
  for (const auto& p : problems) o << "  " << p << "\n";
  return o.str();
}

}  // namespace divesim::snapshot
