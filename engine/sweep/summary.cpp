#include "sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/json_string.hpp"
#include "common/number_format.hpp"
#include "sim/reference_profile.hpp"

namespace divesim::sweep {
namespace {

using common::json_number;
using common::json_string;

// Groups of runs as index lists, over all runs of `plan` in index order.
GroupSummary summarize_group(std::string controller, std::string manoeuvre, std::string disturbance,
                             std::span<const RunRecord> records, const std::vector<std::size_t>& members) {
  GroupSummary g;
  g.controller = std::move(controller);
  g.manoeuvre = std::move(manoeuvre);
  g.disturbance = std::move(disturbance);
  g.runs = members.size();
  const auto& kinds = failure_kind_names();
  g.failures.assign(kinds.size(), 0);
  for (std::size_t i : members) {
    const RunRecord& r = records[i];
    if (!r.failures.empty()) ++g.failed;
    for (const std::string& f : r.failures)
      ++g.failures[static_cast<std::size_t>(std::find(kinds.begin(), kinds.end(), f) - kinds.begin())];
  }
  for (std::size_t m = 0; m < run_metric_names().size(); ++m) {
    std::vector<double> values;
    values.reserve(members.size());
    for (std::size_t i : members) values.push_back(records[i].metrics[m]);
    g.metrics.push_back(metric_stats(std::move(values)));
  }
  return g;
}

std::size_t metric_index(const std::string& name) {
  const auto& names = run_metric_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::invalid_argument("unknown run metric '" + name + "'");
  return static_cast<std::size_t>(it - names.begin());
}

// Pairs of `better` and `baseline` runs with equal manoeuvre, disturbance and sample; m or d
// SIZE_MAX pools that axis.
ComparisonSummary compare(const SweepPlan& plan, std::span<const RunRecord> records, const SweepComparison& c,
                          std::size_t m_only, std::size_t d_only) {
  ComparisonSummary s;
  s.better = c.better, s.baseline = c.baseline, s.metric = c.metric;
  s.manoeuvre = m_only == SIZE_MAX ? "*" : plan.manoeuvres[m_only];
  s.disturbance = d_only == SIZE_MAX ? "*" : plan.disturbances[d_only];
  const std::size_t k = metric_index(c.metric);
  const auto ci = [&](const std::string& label) {
    return static_cast<std::size_t>(std::find(plan.controllers.begin(), plan.controllers.end(), label) -
                                    plan.controllers.begin());
  };
  const std::size_t better = ci(c.better), baseline = ci(c.baseline);
  const std::size_t per_controller = plan.manoeuvres.size() * plan.disturbances.size();
  std::vector<double> differences, better_values, baseline_values;
  for (std::size_t m = 0; m < plan.manoeuvres.size(); ++m) {
    if (m_only != SIZE_MAX && m != m_only) continue;
    for (std::size_t d = 0; d < plan.disturbances.size(); ++d) {
      if (d_only != SIZE_MAX && d != d_only) continue;
      const std::size_t local = m * plan.disturbances.size() + d;
      for (std::int64_t sample = 0; sample < plan.samples; ++sample) {
        const auto run = [&](std::size_t controller) -> const RunRecord& {
          return records[static_cast<std::size_t>(
              static_cast<std::int64_t>(controller * per_controller + local) * plan.samples + sample)];
        };
        const double a = run(better).metrics[k], b = run(baseline).metrics[k];
        ++s.pairs;
        if (std::isfinite(a) && std::isfinite(b)) {
          differences.push_back(a - b);
          better_values.push_back(a);
          baseline_values.push_back(b);
          if (a < b)
            ++s.wins;
          else if (a > b)
            ++s.losses;
          else
            ++s.ties;
        } else if (std::isfinite(a)) {
          ++s.wins;  // the baseline never reached it
        } else if (std::isfinite(b)) {
          ++s.losses;
        } else {
          ++s.ties;
        }
      }
    }
  }
  s.difference = metric_stats(std::move(differences));
  s.better_median = metric_stats(std::move(better_values)).p50;
  s.baseline_median = metric_stats(std::move(baseline_values)).p50;
  return s;
}

void write_stats_json(std::ostringstream& o, const MetricStats& s) {
  o << "{\"n\": " << s.n << ", \"missing\": " << s.missing << ", \"mean\": " << json_number(s.mean)
    << ", \"std\": " << json_number(s.std) << ", \"min\": " << json_number(s.min)
    << ", \"p05\": " << json_number(s.p05) << ", \"p25\": " << json_number(s.p25)
    << ", \"p50\": " << json_number(s.p50) << ", \"p75\": " << json_number(s.p75)
    << ", \"p95\": " << json_number(s.p95) << ", \"max\": " << json_number(s.max) << "}";
}

void write_group_json(std::ostringstream& o, const GroupSummary& g, bool with_case) {
  o << "    {\n";
  o << "      \"controller\": " << json_string(g.controller) << ",\n";
  if (with_case) {
    o << "      \"manoeuvre\": " << json_string(g.manoeuvre) << ",\n";
    o << "      \"disturbance\": " << json_string(g.disturbance) << ",\n";
  }
  o << "      \"runs\": " << g.runs << ",\n      \"failed\": " << g.failed << ",\n      \"failures\": {";
  for (std::size_t k = 0; k < g.failures.size(); ++k)
    o << (k ? ", " : "") << json_string(failure_kind_names()[k]) << ": " << g.failures[k];
  o << "},\n      \"metrics\": {\n";
  for (std::size_t m = 0; m < g.metrics.size(); ++m) {
    o << "        " << json_string(run_metric_names()[m]) << ": ";
    write_stats_json(o, g.metrics[m]);
    o << (m + 1 < g.metrics.size() ? ",\n" : "\n");
  }
  o << "      }\n    }";
}

Band band_of(const std::vector<const std::vector<double>*>& series, std::size_t points) {
  Band b;
  for (auto* v : {&b.min, &b.p05, &b.p50, &b.p95, &b.max}) v->assign(points, common::kNaN);
  std::vector<double> values;
  for (std::size_t k = 0; k < points; ++k) {
    values.clear();
    for (const auto* s : series)
      if (k < s->size() && std::isfinite((*s)[k])) values.push_back((*s)[k]);
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    b.min[k] = values.front();
    b.p05[k] = percentile(values, 0.05);
    b.p50[k] = percentile(values, 0.50);
    b.p95[k] = percentile(values, 0.95);
    b.max[k] = values.back();
  }
  return b;
}

void check_complete(const SweepPlan& plan, std::span<const RunRecord> records) {
  if (static_cast<std::int64_t>(records.size()) != plan.run_count())
    throw std::invalid_argument("sweep summary: expected " + std::to_string(plan.run_count()) +
                                " runs, got " + std::to_string(records.size()));
  for (std::size_t i = 0; i < records.size(); ++i)
    if (records[i].index != static_cast<std::int64_t>(i))
      throw std::invalid_argument("sweep summary: the records are not all runs in index order");
}

}  // namespace

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return common::kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

MetricStats metric_stats(std::vector<double> values) {
  MetricStats s;
  const auto finite_end =
      std::partition(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  s.missing = static_cast<std::size_t>(values.end() - finite_end);
  values.erase(finite_end, values.end());
  s.n = values.size();
  if (values.empty()) {
    s.mean = s.std = s.min = s.p05 = s.p25 = s.p50 = s.p75 = s.p95 = s.max = common::kNaN;
    return s;
  }
  std::sort(values.begin(), values.end());  // sums in sorted order: independent of the input order
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(squares / static_cast<double>(s.n - 1)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  s.p05 = percentile(values, 0.05);
  s.p25 = percentile(values, 0.25);
  s.p50 = percentile(values, 0.50);
  s.p75 = percentile(values, 0.75);
  s.p95 = percentile(values, 0.95);
  return s;
}

SweepSummary summarize_sweep(const SweepPlan& plan, std::span<const RunRecord> records) {
  check_complete(plan, records);
  SweepSummary out;
  const auto samples = static_cast<std::size_t>(plan.samples);
  const std::size_t per_controller = plan.manoeuvres.size() * plan.disturbances.size();
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    std::vector<std::size_t> members;
    for (std::size_t i = c * per_controller * samples; i < (c + 1) * per_controller * samples; ++i)
      members.push_back(i);
    out.controllers.push_back(summarize_group(plan.controllers[c], "*", "*", records, members));
  }
  for (std::size_t k = 0; k < plan.case_count(); ++k) {
    std::vector<std::size_t> members;
    for (std::size_t i = k * samples; i < (k + 1) * samples; ++i) members.push_back(i);
    out.cases.push_back(summarize_group(plan.controllers[plan.controller_of(k)],
                                        plan.manoeuvres[plan.manoeuvre_of(k)],
                                        plan.disturbances[plan.disturbance_of(k)], records, members));
  }
  for (const SweepComparison& c : plan.comparisons) {
    for (std::size_t m = 0; m < plan.manoeuvres.size(); ++m)
      for (std::size_t d = 0; d < plan.disturbances.size(); ++d)
        out.comparisons.push_back(compare(plan, records, c, m, d));
    out.comparisons.push_back(compare(plan, records, c, SIZE_MAX, SIZE_MAX));
  }
  return out;
}

Envelope case_envelope(const SweepPlan& plan, std::span<const RunRecord> records, std::size_t case_index) {
  Envelope e;
  e.t = plan.envelope_times(case_index);
  const std::size_t m = plan.manoeuvre_of(case_index);
  scenario::ReferenceConfig config;
  config.depth = plan.depth_points[m];
  model::RigidState start;
  start.eta[2] = plan.start_depths[m];
  const sim::ReferenceProfile reference(config, start);
  for (double t : e.t) e.reference.push_back(reference.at(t).z);
  std::vector<const std::vector<double>*> depth, pitch;
  for (const RunRecord& r : records) {
    if (r.case_index != case_index) continue;
    ++e.runs;
    depth.push_back(&r.depth);
    pitch.push_back(&r.pitch);
  }
  e.depth = band_of(depth, e.t.size());
  e.pitch = band_of(pitch, e.t.size());
  return e;
}

std::string summary_json(const SweepPlan& plan, const SweepSummary& s) {
  std::ostringstream o;
  o << "{\n  \"sweep\": " << json_string(plan.name)
    << ",\n  \"description\": " << json_string(plan.description) << ",\n  \"seed\": " << plan.seed
    << ",\n  \"samples\": " << plan.samples << ",\n  \"runs\": " << plan.run_count()
    << ",\n  \"final_window_s\": " << json_number(plan.final_window)
    << ",\n  \"failure_limits\": {\"max_pitch_rad\": " << json_number(plan.failures.max_pitch)
    << ", \"min_depth_m\": " << json_number(plan.failures.min_depth)
    << ", \"settle_band_m\": " << json_number(plan.failures.settle_band) << "},\n  \"controllers\": [\n";
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    write_group_json(o, s.controllers[i], false);
    o << (i + 1 < s.controllers.size() ? ",\n" : "\n");
  }
  o << "  ],\n  \"cases\": [\n";
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    write_group_json(o, s.cases[i], true);
    o << (i + 1 < s.cases.size() ? ",\n" : "\n");
  }
  o << "  ],\n  \"comparisons\": [\n";
  for (std::size_t i = 0; i < s.comparisons.size(); ++i) {
    const ComparisonSummary& c = s.comparisons[i];
    o << "    {\"better\": " << json_string(c.better) << ", \"baseline\": " << json_string(c.baseline)
      << ", \"metric\": " << json_string(c.metric) << ", \"manoeuvre\": " << json_string(c.manoeuvre)
      << ", \"disturbance\": " << json_string(c.disturbance) << ",\n     \"pairs\": " << c.pairs
      << ", \"wins\": " << c.wins << ", \"losses\": " << c.losses << ", \"ties\": " << c.ties
      << ", \"better_median\": " << json_number(c.better_median)
      << ", \"baseline_median\": " << json_number(c.baseline_median) << ",\n     \"difference\": ";
    write_stats_json(o, c.difference);
    o << "}" << (i + 1 < s.comparisons.size() ? ",\n" : "\n");
  }
  o << "  ]\n}\n";
  return o.str();
}

std::string summary_csv(const SweepSummary& s) {
  std::string out = "controller,manoeuvre,disturbance,runs,failed";
  for (std::string_view k : failure_kind_names()) {
    out += ",failed_";
    out += k;
  }
  for (std::string_view m : run_metric_names())
    for (const char* stat : {"n", "missing", "mean", "std", "min", "p05", "p25", "p50", "p75", "p95", "max"})
      common::append_csv_field(out, std::string(m) + "." + stat);
  out += '\n';
  for (const auto* groups : {&s.controllers, &s.cases}) {
    for (const GroupSummary& g : *groups) {
      out += g.controller + "," + g.manoeuvre + "," + g.disturbance + "," + std::to_string(g.runs) + "," +
             std::to_string(g.failed);
      for (std::size_t f : g.failures) common::append_csv_field(out, std::to_string(f));
      for (const MetricStats& m : g.metrics) {
        common::append_csv_field(out, std::to_string(m.n) + "," + std::to_string(m.missing));
        for (double v : {m.mean, m.std, m.min, m.p05, m.p25, m.p50, m.p75, m.p95, m.max})
          common::append_csv_field(out, common::format_number(v));
      }
      out += '\n';
    }
  }
  return out;
}

std::string envelopes_csv(const SweepPlan& plan, std::span<const RunRecord> records) {
  check_complete(plan, records);
  std::string out = "controller,manoeuvre,disturbance,t_s,depth_ref_m";
  for (const char* q : {"depth", "pitch"})
    for (const char* stat : {"min", "p05", "p50", "p95", "max"})
      common::append_csv_field(out,
                               std::string(q) + "_" + stat + (std::string(q) == "depth" ? "_m" : "_rad"));
  out += '\n';
  for (std::size_t k = 0; k < plan.case_count(); ++k) {
    const auto first = static_cast<std::size_t>(static_cast<std::int64_t>(k) * plan.samples);
    const Envelope e = case_envelope(plan, records.subspan(first, static_cast<std::size_t>(plan.samples)), k);
    const std::string prefix = plan.controllers[plan.controller_of(k)] + "," +
                               plan.manoeuvres[plan.manoeuvre_of(k)] + "," +
                               plan.disturbances[plan.disturbance_of(k)] + ",";
    for (std::size_t i = 0; i < e.t.size(); ++i) {
      out += prefix + common::format_number(e.t[i]) + "," + common::format_number(e.reference[i]);
      for (const Band* b : {&e.depth, &e.pitch})
        for (const auto* v : {&b->min, &b->p05, &b->p50, &b->p95, &b->max})
          common::append_csv_field(out, common::format_number((*v)[i]));
      out += '\n';
    }
  }
  return out;
}

}  // namespace divesim::sweep
