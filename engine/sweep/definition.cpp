#include "sweep/definition.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "common/number_format.hpp"
#include "common/paths.hpp"
#include "common/units.hpp"
#include "scenario/scenario_disturbance_sections.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/scenario_sections.hpp"
#include "scenario/toml_reader.hpp"
#include "sweep/run.hpp"

namespace divesim::sweep {
namespace {

// Labels name output files and CSV fields: letters, digits, '_' and '-' only.
bool valid_label(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

void check_label(scenario::TableReader t, std::string_view key, const std::string& label,
                 std::set<std::string>& seen, std::string_view what) {
  if (!valid_label(label)) {
    t.error(key, "expected a " + std::string(what) +
                     " name of letters, digits, '_' and '-' (at most 64), got \"" + label + "\"");
  } else if (label.find("__") != std::string::npos) {
    t.error(key,
            "expected no \"__\" in a " + std::string(what) + " name (it separates the parts of case names)");
  } else if (!seen.insert(label).second) {
    t.error(key, "the " + std::string(what) + " name \"" + label + "\" is used twice");
  }
}

// Builds the case's scenario from the base and the axes, writes it and loads it back: the whole
// scenario check runs on it, and what is kept is exactly what `divesim run` would load.
SweepCase make_case(const SweepDefinition& def, const scenario::Scenario& base,
                    const std::optional<scenario::UncertaintyConfig>& uncertainty, std::size_t c,
                    std::size_t m, std::size_t d, const std::filesystem::path& base_dir) {
  const SweepController& controller = def.controllers[c];
  const SweepManoeuvre& manoeuvre = def.manoeuvres[m];
  const SweepDisturbance& disturbance = def.disturbances[d];
  SweepCase out;
  out.controller = c, out.manoeuvre = m, out.disturbance = d;
  out.id = controller.label + "__" + manoeuvre.name + "__" + disturbance.name;

  scenario::Scenario s = base;
  s.name = out.id;
  s.description =
      "sweep " + def.name + ": " + controller.label + ", " + manoeuvre.name + ", " + disturbance.name;
  s.seed = sample_seed(def.seed, 0);
  s.control = controller.control;
  s.schedule.clear();
  s.reference = manoeuvre.reference;
  if (manoeuvre.initial) s.initial = *manoeuvre.initial;
  if (manoeuvre.duration) s.duration = *manoeuvre.duration;
  if (disturbance.environment) s.environment = *disturbance.environment;
  if (disturbance.sensors) s.sensors = *disturbance.sensors;
  if (uncertainty) s.uncertainty = *uncertainty;

  out.scenario_toml = scenario::scenario_to_toml(s);
  try {
    out.scenario =
        scenario::parse_scenario(out.scenario_toml, def.source.string() + " (case " + out.id + ")", base_dir);
  } catch (const common::InputError& e) {
    std::vector<std::string> messages{
        def.source.string() + ": case " + out.id +
        " does not make a valid scenario (line and column refer to the case's resolved "
        "scenario text):"};
    messages.insert(messages.end(), e.messages().begin(), e.messages().end());
    throw common::InputError(messages, e.total() + 1);
  }
  // The resolved text again from what was loaded, so the file beside the results reloads to it.
  // Its provenance line names the sweep, not the path it was read from, so shards of the same sweep
  // started from other directories write the same bytes.
  out.scenario.source = "sweep " + def.name + ", case " + out.id;
  out.scenario_toml = scenario::scenario_to_toml(out.scenario);
  return out;
}

SweepDefinition parse_document(scenario::TomlDocument& doc, const std::filesystem::path& source,
                               const std::filesystem::path& dir) {
  common::Diagnostics& diag = doc.diagnostics();
  scenario::TableReader root = doc.root();
  SweepDefinition def;
  def.source = source;
  def.name = root.string_or("name", source.stem().string());
  def.description = root.string_or("description", "");
  if (!valid_label(def.name))
    root.error("name", "expected a name of letters, digits, '_' and '-' (at most 64)");
  if (def.description.find_first_of("\n\r") != std::string::npos)
    root.error("description", "expected one line");
  def.seed =
      static_cast<std::uint64_t>(root.integer_or("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  def.samples = root.integer_or("samples", 1, 1, 1000000);
  def.envelope_rate = root.number_or("envelope_rate_hz", 1.0, scenario::Range::open_closed(0, 100), "Hz");
  def.final_window = root.number_or("final_window_s", 30.0, scenario::Range::open_closed(0, 1e6), "s");

  scenario::TableReader failures = root.section("failures");
  def.failures.max_pitch = common::deg_to_rad(
      failures.number_or("max_pitch_deg", 30.0, scenario::Range::open_closed(0, 90), "deg"));
  def.failures.min_depth =
      failures.number_or("min_depth_m", def.failures.min_depth, scenario::Range::closed(0, 11000), "m");
  def.failures.settle_band =
      failures.number_or("settle_band_m", def.failures.settle_band, scenario::Range::positive(), "m");

  // The base scenario: vehicle, physics, actuators, duration; its own errors are its file's.
  const std::string written = root.string("scenario");
  std::optional<scenario::Scenario> base;
  if (root.has("scenario")) {
    try {
      base = scenario::load_scenario(common::path_relative_to(dir, written));
    } catch (const common::InputError& e) {
      diag.append(e);
    }
  }

  std::set<std::string> labels;
  for (scenario::TableReader t : root.array_of_tables("controller")) {
    SweepController c;
    const std::string label = t.optional_string("label").value_or(t.string_or("controller", ""));
    c.control = scenario::sections::parse_control(t, dir).value_or(scenario::ControlConfig{});
    c.label = label;
    check_label(t, t.has("label") ? "label" : "controller", c.label, labels, "controller");
    def.controllers.push_back(std::move(c));
  }
  std::set<std::string> manoeuvres;
  for (scenario::TableReader t : root.array_of_tables("manoeuvre")) {
    SweepManoeuvre m;
    m.name = t.string("name");
    check_label(t, "name", m.name, manoeuvres, "manoeuvre");
    if (scenario::TableReader initial = t.section("initial"); initial.present())
      m.initial = scenario::sections::parse_initial(initial);
    m.reference = scenario::sections::parse_reference(t.table("reference"));
    if (m.reference.depth.empty() && t.section("reference").present())
      t.section("reference")
          .table_error("table '" + t.path() + ".reference': expected at least one [[" + t.path() +
                       ".reference.depth]] entry (sweeps compare depth manoeuvres)");
    m.duration = t.optional_number("duration_s", scenario::Range::open_closed(0, 1e6), "s");
    def.manoeuvres.push_back(std::move(m));
  }
  std::set<std::string> disturbances;
  for (scenario::TableReader t : root.array_of_tables("disturbance")) {
    SweepDisturbance d;
    d.name = t.string("name");
    check_label(t, "name", d.name, disturbances, "disturbance");
    if (scenario::TableReader e = t.section("environment"); e.present())
      d.environment = scenario::sections::parse_environment(e);
    scenario::TableReader sensors = t.section("sensors"), estimator = t.section("estimator");
    if (sensors.present() || estimator.present())
      d.sensors = scenario::sections::parse_sensors(sensors, estimator);
    def.disturbances.push_back(std::move(d));
  }
  if (def.controllers.empty()) root.error("controller", "expected at least one [[controller]] entry");
  if (def.manoeuvres.empty()) root.error("manoeuvre", "expected at least one [[manoeuvre]] entry");
  if (def.disturbances.empty()) def.disturbances.push_back({"none", std::nullopt, std::nullopt});

  const auto metrics = run_metric_names();
  for (scenario::TableReader t : root.array_of_tables("comparison")) {
    SweepComparison c;
    c.better = t.string("better");
    c.baseline = t.string("baseline");
    c.metric = t.choice_or("metric", metrics, c.metric);
    for (const auto& [key, label] : {std::pair{"better", c.better}, std::pair{"baseline", c.baseline}})
      if (t.has(key) && !labels.contains(label))
        t.error(key, "expected one of the [[controller]] labels, got \"" + label + "\"");
    if (c.better == c.baseline) t.error("baseline", "expected two different controllers");
    def.comparisons.push_back(c);
  }

  std::optional<scenario::UncertaintyConfig> uncertainty;
  if (scenario::TableReader u = root.section("uncertainty"); u.present() && base)
    uncertainty = scenario::sections::parse_uncertainty(u, base->vehicle, diag);

  // Checks that need the base scenario's rates.
  if (base) {
    const double per_sample = base->physics.output_rate / def.envelope_rate;
    if (std::abs(per_sample - std::round(per_sample)) > 1e-9 * per_sample || std::round(per_sample) < 1)
      root.error("envelope_rate_hz", "expected an integer divisor of the base scenario's output_rate_hz = " +
                                         common::format_number(base->physics.output_rate) + " Hz, got " +
                                         common::format_number(def.envelope_rate) + " Hz");
    // Disturbance sections are checked against [physics] when each case loads back; the wave rate
    // needs deriving there too, so nothing more here.
  }
  doc.finish();  // every error so far, with positions in the sweep file

  const auto& spec = (uncertainty ? *uncertainty : base->uncertainty).spec;
  for (const auto& p : spec.perturbations) def.perturbed.push_back(p.parameter);
  for (std::size_t c = 0; c < def.controllers.size(); ++c)
    for (std::size_t m = 0; m < def.manoeuvres.size(); ++m)
      for (std::size_t d = 0; d < def.disturbances.size(); ++d)
        def.cases.push_back(make_case(def, *base, uncertainty, c, m, d, dir));
  return def;
}

}  // namespace

std::uint64_t sample_seed(std::uint64_t sweep_seed, std::int64_t sample) {
  const auto s = static_cast<std::uint64_t>(sample);
  std::seed_seq seq{static_cast<std::uint32_t>(sweep_seed), static_cast<std::uint32_t>(sweep_seed >> 32),
                    static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s >> 32)};
  std::array<std::uint32_t, 2> out{};
  seq.generate(out.begin(), out.end());
  return ((static_cast<std::uint64_t>(out[0]) << 32) | out[1]) & 0x7fffffffffffffffULL;
}

SweepDefinition load_sweep(const std::filesystem::path& path) {
  scenario::TomlDocument doc = scenario::TomlDocument::parse_file(path);
  return parse_document(doc, path,
                        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

SweepDefinition parse_sweep(std::string_view text, const std::string& display_name,
                            const std::filesystem::path& base_dir) {
  scenario::TomlDocument doc = scenario::TomlDocument::parse_string(text, display_name);
  return parse_document(doc, display_name, base_dir);
}

}  // namespace divesim::sweep
