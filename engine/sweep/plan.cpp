#include "sweep/plan.hpp"

#include <cmath>
#include <limits>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_sections.hpp"
#include "scenario/toml_reader.hpp"
#include "scenario/toml_writer.hpp"
#include "sweep/run.hpp"

namespace divesim::sweep {

std::vector<double> envelope_grid(double duration, double rate) {
  const auto points = static_cast<std::int64_t>(std::floor(duration * rate + 1e-9)) + 1;
  std::vector<double> t(static_cast<std::size_t>(points));
  for (std::int64_t k = 0; k < points; ++k) t[static_cast<std::size_t>(k)] = static_cast<double>(k) / rate;
  return t;
}

std::size_t SweepPlan::disturbance_of(std::size_t c) const {
  return c % disturbances.size();
}
std::size_t SweepPlan::manoeuvre_of(std::size_t c) const {
  return (c / disturbances.size()) % manoeuvres.size();
}
std::size_t SweepPlan::controller_of(std::size_t c) const {
  return c / (disturbances.size() * manoeuvres.size());
}

std::string SweepPlan::case_id(std::size_t c) const {
  return controllers.at(controller_of(c)) + "__" + manoeuvres.at(manoeuvre_of(c)) + "__" +
         disturbances.at(disturbance_of(c));
}

std::vector<double> SweepPlan::envelope_times(std::size_t c) const {
  return envelope_grid(case_durations.at(c), envelope_rate);
}

SweepPlan plan_of(const SweepDefinition& def) {
  SweepPlan p;
  p.name = def.name;
  p.description = def.description;
  p.seed = def.seed;
  p.samples = def.samples;
  p.envelope_rate = def.envelope_rate;
  p.final_window = def.final_window;
  p.failures = def.failures;
  for (const auto& c : def.controllers) p.controllers.push_back(c.label);
  for (std::size_t m = 0; m < def.manoeuvres.size(); ++m) {
    p.manoeuvres.push_back(def.manoeuvres[m].name);
    const scenario::Scenario& s =
        def.cases.at(m * def.disturbances.size()).scenario;  // controller 0's case of it
    p.start_depths.push_back(s.initial.state.eta[2]);
    p.depth_points.push_back(s.reference.depth);
  }
  for (const auto& d : def.disturbances) p.disturbances.push_back(d.name);
  p.perturbed = def.perturbed;
  p.comparisons = def.comparisons;
  for (const auto& c : def.cases) p.case_durations.push_back(c.scenario.duration);
  return p;
}

std::string plan_toml(const SweepPlan& p) {
  scenario::TomlWriter out;
  out.comment(
      "divesim sweep plan 1: what the results of this sweep are a sample of (written by divesim sweep;");
  out.comment("`divesim sweep merge` reads it). Run i is sample i % samples of case i / samples.");
  out.string("name", p.name);
  out.string("description", p.description);
  out.integer("seed", static_cast<std::int64_t>(p.seed));
  out.integer("samples", p.samples);
  out.number("envelope_rate_hz", p.envelope_rate);
  out.number("final_window_s", p.final_window);
  out.table("failures");
  out.raw("max_pitch_deg", common::format_degrees_exact(p.failures.max_pitch));
  out.number("min_depth_m", p.failures.min_depth);
  out.number("settle_band_m", p.failures.settle_band);
  for (const auto& c : p.controllers) {
    out.array_table("controller");
    out.string("label", c);
  }
  for (std::size_t m = 0; m < p.manoeuvres.size(); ++m) {
    out.array_table("manoeuvre");
    out.string("name", p.manoeuvres[m]);
    out.number("start_depth_m", p.start_depths[m]);
    scenario::sections::write_depth_points(p.depth_points[m], "manoeuvre.depth", out);
  }
  for (const auto& d : p.disturbances) {
    out.array_table("disturbance");
    out.string("name", d);
  }
  for (const auto& q : p.perturbed) {
    out.array_table("perturbed");
    out.string("parameter", q);
  }
  for (const auto& c : p.comparisons) {
    out.array_table("comparison");
    out.string("better", c.better);
    out.string("baseline", c.baseline);
    out.string("metric", c.metric);
  }
  for (std::size_t i = 0; i < p.case_durations.size(); ++i) {
    out.array_table("case");
    out.string("id", p.case_id(i));
    out.number("duration_s", p.case_durations[i]);
  }
  return out.text();
}

namespace {

SweepPlan parse_document(scenario::TomlDocument& doc) {
  scenario::TableReader root = doc.root();
  SweepPlan p;
  p.name = root.string("name");
  p.description = root.string_or("description", "");
  p.seed =
      static_cast<std::uint64_t>(root.integer_or("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  p.samples = root.integer_or("samples", 1, 1, 1000000);
  p.envelope_rate = root.number("envelope_rate_hz", scenario::Range::open_closed(0, 100), "Hz");
  p.final_window = root.number("final_window_s", scenario::Range::positive(), "s");
  scenario::TableReader f = root.table("failures");
  p.failures.max_pitch =
      common::deg_to_rad(f.number("max_pitch_deg", scenario::Range::open_closed(0, 90), "deg"));
  p.failures.min_depth = f.number("min_depth_m", scenario::Range::non_negative(), "m");
  p.failures.settle_band = f.number("settle_band_m", scenario::Range::positive(), "m");
  for (scenario::TableReader t : root.array_of_tables("controller"))
    p.controllers.push_back(t.string("label"));
  for (scenario::TableReader t : root.array_of_tables("manoeuvre")) {
    p.manoeuvres.push_back(t.string("name"));
    p.start_depths.push_back(t.number("start_depth_m", scenario::Range::non_negative(), "m"));
    std::vector<scenario::DepthPoint> points;
    for (scenario::TableReader d : t.array_of_tables("depth"))
      points.push_back({d.number("t_s", scenario::Range::non_negative(), "s"),
                        d.number("depth_m", scenario::Range::non_negative(), "m"),
                        d.optional_number("rate_m_s", scenario::Range::positive(), "m/s")});
    p.depth_points.push_back(std::move(points));
  }
  for (scenario::TableReader t : root.array_of_tables("disturbance"))
    p.disturbances.push_back(t.string("name"));
  for (scenario::TableReader t : root.array_of_tables("perturbed"))
    p.perturbed.push_back(t.string("parameter"));
  const auto& metrics = run_metric_names();
  for (scenario::TableReader t : root.array_of_tables("comparison"))
    p.comparisons.push_back(
        {t.string("better"), t.string("baseline"), t.choice_or("metric", metrics, "iae_m_s")});
  const std::vector<scenario::TableReader> cases = root.array_of_tables("case");
  if (p.controllers.empty() || p.manoeuvres.empty() || p.disturbances.empty() ||
      cases.size() != p.case_count()) {
    root.table_error(
        "expected at least one controller, manoeuvre and disturbance, and one [[case]] per combination");
  } else {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      scenario::TableReader c = cases[i];
      const std::string id = c.string("id");
      if (id != p.case_id(i))
        c.error("id", "expected \"" + p.case_id(i) + "\" (case order), got \"" + id + "\"");
      p.case_durations.push_back(c.number("duration_s", scenario::Range::positive(), "s"));
    }
  }
  doc.finish();
  return p;
}

}  // namespace

SweepPlan parse_plan(std::string_view text, const std::string& display_name) {
  scenario::TomlDocument doc = scenario::TomlDocument::parse_string(text, display_name);
  return parse_document(doc);
}

SweepPlan read_plan(const std::filesystem::path& path) {
  scenario::TomlDocument doc = scenario::TomlDocument::parse_file(path);
  return parse_document(doc);
}

}  // namespace divesim::sweep
