#include "tolerance.hpp"

#include <cmath>
#include <string_view>

namespace divesim::snapshot {
namespace {

bool ends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

}  // namespace

double Tolerance::bound(double expected) const {
  return abs + rel * std::fabs(expected);
}

bool Tolerance::accepts(double expected, double actual) const {
  if (std::isnan(expected) || std::isnan(actual)) return std::isnan(expected) && std::isnan(actual);
  if (std::isinf(expected) || std::isinf(actual)) return expected == actual;
  return std::fabs(actual - expected) <= bound(expected);
}

Tolerance telemetry_tolerance(const std::string& column) {
  // Sample times come from tick counts, never from a running sum: they must match to the rounding.
  if (column == "t_s") return {1e-9, 0.0};
  if (ends_with(column, "_rad_s")) return {1e-6, 1e-6};  // p, q, r: 6e-5 deg/s
  if (ends_with(column, "_m_s")) return {1e-5, 1e-6};    // u, v, w, speed reference: 10 um/s
  if (ends_with(column, "_rad")) return {1e-5, 1e-6};    // attitude and fins: 6e-4 deg
  if (ends_with(column, "_m")) return {1e-4, 1e-6};  // position and depth reference: 0.1 mm (+1 ppm of range)
  if (ends_with(column, "_N")) return {1e-4, 1e-6};  // thrust
  // Controller internals (adaptive parameters, reference models, fired rules) in their own units.
  return {1e-6, 1e-5};
}

Tolerance metric_tolerance(const std::string& metric) {
  // Event times are sample times (t90, settling, step start, time at the limit): the same sample or fail.
  if (ends_with(metric, "_time_s") || metric == "duration_s") return {1e-9, 0.0};
  if (ends_with(metric, "_pct")) return {1e-3, 1e-6};
  return {1e-6, 1e-6};
}

}  // namespace divesim::snapshot
