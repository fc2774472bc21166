#include "app/metrics_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli_support.hpp"
#include "common/units.hpp"

namespace divesim::app {
namespace {

const telemetry::StepResponse* step_of(const telemetry::RunMetrics& m, bool& is_depth) {
  is_depth = m.depth.has_value();
  return m.depth ? &*m.depth : (m.pitch ? &*m.pitch : nullptr);
}

}  // namespace

std::string metrics_line(const telemetry::RunMetrics& m) {
  bool depth = false;
  const telemetry::StepResponse* s = step_of(m, depth);
  if (!s) return "";
  std::ostringstream o;
  const double scale = depth ? 1.0 : 180.0 / common::kPi;
  const char* unit = depth ? "m" : "deg";
  o << (depth ? "depth      " : "pitch      ") << "t90 " << fixed(s->rise_time, 1) << " s, settled 5 % "
    << fixed(s->settling_time_5, 1) << " s, 2 % " << fixed(s->settling_time_2, 1) << " s, overshoot "
    << fixed(s->overshoot, 1) << " %, steady error " << fixed(s->steady_state_error * scale, 3, true) << " "
    << unit << ", IAE " << fixed(s->iae * scale, 1) << " " << unit << " s, RMS error "
    << fixed(s->rms_error * scale, 3) << " " << unit << ", max " << fixed(s->max_error * scale, 2) << " "
    << unit << "\n";
  o << "stern      travel " << fixed(common::rad_to_deg(m.stern_travel), 0) << " deg, at its limit "
    << fixed(m.stern_time_saturated, 1) << " s (" << fixed(100 * m.stern_saturated_fraction, 1)
    << " %); max |pitch| " << fixed(common::rad_to_deg(m.pitch_excursion), 2) << " deg\n";
  return o.str();
}

std::string comparison_table(const std::vector<ComparisonRow>& rows) {
  struct Column {
    std::string title;
    std::vector<std::string> cells;
  };
  std::vector<Column> cols{
      {"controller", {}}, {"t90 s", {}}, {"5% s", {}},    {"2% s", {}},           {"overshoot %", {}},
      {"steady err", {}}, {"IAE", {}},   {"RMS err", {}}, {"max|pitch| deg", {}}, {"stern travel deg", {}},
      {"at limit s", {}}, {"wall s", {}}};
  for (const auto& r : rows) {
    const auto& m = r.metrics;
    bool depth = false;
    const telemetry::StepResponse* s = step_of(m, depth);
    const double scale = depth ? 1.0 : 180.0 / common::kPi;
    const std::string unit = depth ? " m" : " deg";
    const auto value = [&](double v, int d) { return s ? fixed(v, d) : std::string("-"); };
    cols[0].cells.push_back(m.controller + (m.complete ? "" : " (stopped)"));
    cols[1].cells.push_back(value(s ? s->rise_time : 0, 1));
    cols[2].cells.push_back(value(s ? s->settling_time_5 : 0, 1));
    cols[3].cells.push_back(value(s ? s->settling_time_2 : 0, 1));
    cols[4].cells.push_back(value(s ? s->overshoot : 0, 1));
    cols[5].cells.push_back(s ? fixed(s->steady_state_error * scale, 3, true) + unit : "-");
    cols[6].cells.push_back(s ? fixed(s->iae * scale, 1) : "-");
    cols[7].cells.push_back(s ? fixed(s->rms_error * scale, 3) + unit : "-");
    cols[8].cells.push_back(fixed(common::rad_to_deg(m.pitch_excursion), 2));
    cols[9].cells.push_back(fixed(common::rad_to_deg(m.stern_travel), 0));
    cols[10].cells.push_back(fixed(m.stern_time_saturated, 1));
    cols[11].cells.push_back(fixed(r.wall_s, 2));
  }
  std::vector<std::size_t> width;
  for (const auto& c : cols) {
    std::size_t w = c.title.size();
    for (const auto& cell : c.cells) w = std::max(w, cell.size());
    width.push_back(w);
  }
  std::ostringstream o;
  const auto line = [&](const auto& cell_of) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const std::string text = cell_of(i);
      if (i == 0)
        o << text << std::string(width[i] - text.size(), ' ');
      else
        o << "  " << std::string(width[i] - text.size(), ' ') << text;
    }
    o << "\n";
  };
  line([&](std::size_t i) { return cols[i].title; });
  for (std::size_t r = 0; r < rows.size(); ++r) line([&](std::size_t i) { return cols[i].cells[r]; });
  return o.str();
}

}  // namespace divesim::app
