// [environment] section of a scenario: ocean current, regular and irregular waves, the hull's strip
// model (docs/scenario-format.md; models in docs/environment.md). Degrees in the file, radians inside;
// correlation times in the file, their inverse mu inside.
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_disturbance_sections.hpp"

namespace divesim::scenario::sections {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::array<std::string_view, 2> kSpectra = {"pierson_moskowitz", "jonswap"};

// Text t with 1 / parse(t) == mu exactly, so a written correlation time reloads to the same mu: the
// shortest among the doubles next to 1 / mu.
std::string format_reciprocal_exact(double mu) {
  const double guess = 1.0 / mu;
  std::string best;
  double below = guess, above = guess;
  for (int step = 0; step < 16; ++step) {
    for (double candidate : {below, above}) {
      const std::string text = common::format_number(candidate);
      const auto back = common::parse_number(text);
      if (back && 1.0 / *back == mu && (best.empty() || text.size() < best.size())) best = text;
    }
    below = std::nextafter(below, 0.0);
    above = std::nextafter(above, kInf);
  }
  return best.empty() ? common::format_number(guess) : best;
}

// How one Gauss-Markov process is spelled: its unit suffix and the scale from file units to SI.
struct ProcessSpelling {
  std::string_view suffix;  // "m_s" or "deg"
  bool degrees;
  Range mean, sigma;
};

std::string key(std::string_view stem, std::string_view suffix) {
  return std::string(stem) + "_" + std::string(suffix);
}

// [environment.current.<process>]: mean, sigma, correlation_time_s, min, max, initial.
world::GaussMarkovParams parse_process(TableReader t, world::GaussMarkovParams p, const ProcessSpelling& s) {
  const std::string unit = s.degrees ? "deg" : "m/s";
  p.mean =
      to_si(t.number_or(key("mean", s.suffix), s.degrees ? common::rad_to_deg(p.mean) : p.mean, s.mean, unit),
            s.degrees);
  p.sigma = to_si(t.number_or(key("sigma", s.suffix), 0.0, s.sigma, unit), s.degrees);
  const double tc = t.number_or("correlation_time_s", 1.0 / p.mu, Range::open_closed(0, 1e7), "s");
  p.mu = 1.0 / tc;
  if (const auto lo = t.optional_number(key("min", s.suffix), s.mean, unit)) p.lower = to_si(*lo, s.degrees);
  if (const auto hi = t.optional_number(key("max", s.suffix), s.mean, unit)) p.upper = to_si(*hi, s.degrees);
  if (const auto x0 = t.optional_number(key("initial", s.suffix), s.mean, unit))
    p.initial = to_si(*x0, s.degrees);
  if (!(p.lower <= p.upper)) {
    t.error(key("max", s.suffix), "expected max >= min");
  } else if (p.mean < p.lower || p.mean > p.upper) {
    t.error(key("mean", s.suffix), "expected the mean within [min, max]");
  }
  if (!std::isnan(p.initial) && (p.initial < p.lower || p.initial > p.upper))
    t.error(key("initial", s.suffix), "expected the initial value within [min, max]");
  return p;
}

void write_process(const world::GaussMarkovParams& p, const world::GaussMarkovParams& defaults,
                   const ProcessSpelling& s, const std::string& table, TomlWriter& out) {
  out.table(table);
  out.raw(key("mean", s.suffix), from_si(p.mean, s.degrees));
  out.raw(key("sigma", s.suffix), from_si(p.sigma, s.degrees));
  out.raw("correlation_time_s", format_reciprocal_exact(p.mu));
  if (std::isfinite(p.lower) && p.lower != defaults.lower)
    out.raw(key("min", s.suffix), from_si(p.lower, s.degrees));
  if (std::isfinite(p.upper)) out.raw(key("max", s.suffix), from_si(p.upper, s.degrees));
  if (!std::isnan(p.initial)) out.raw(key("initial", s.suffix), from_si(p.initial, s.degrees));
}

const ProcessSpelling kSpeed{"m_s", false, Range::closed(0, 5), Range::closed(0, 2)};
const ProcessSpelling kDirection{"deg", true, Range::closed(-360, 360), Range::closed(0, 180)};
const ProcessSpelling kVertical{"m_s", false, Range::closed(-1, 1), Range::closed(0, 1)};

std::optional<world::CurrentParams> parse_current(TableReader c) {
  if (!c.present()) return std::nullopt;
  world::CurrentParams p;
  p.speed = parse_process(c.section("speed"), p.speed, kSpeed);
  p.direction = parse_process(c.section("direction"), p.direction, kDirection);
  p.vertical = parse_process(c.section("vertical"), p.vertical, kVertical);
  double previous = -kInf;
  for (TableReader point : c.array_of_tables("profile")) {
    world::CurrentProfilePoint q;
    q.depth = point.number("depth_m", Range::closed(0, 11000), "m");
    q.speed_factor = point.number_or("speed_factor", 1.0, Range::closed(0, 10), "");
    q.direction_offset =
        common::deg_to_rad(point.number_or("direction_offset_deg", 0.0, Range::closed(-360, 360), "deg"));
    if (!(q.depth > previous))
      point.error("depth_m", "expected depths strictly increasing along the profile, got " +
                                 common::format_number(q.depth) + " m after " +
                                 common::format_number(previous) + " m");
    previous = q.depth;
    p.profile.push_back(q);
  }
  return p;
}

world::RegularWaveParams parse_regular(TableReader w) {
  world::RegularWaveParams r;
  r.amplitude = w.number("amplitude_m", Range::closed(0, 20), "m");
  r.period = w.number("period_s", Range::closed(0.5, 60), "s");
  r.direction = common::deg_to_rad(w.number_or("direction_deg", 0.0, Range::closed(-360, 360), "deg"));
  r.phase = common::deg_to_rad(w.number_or("phase_deg", 0.0, Range::closed(-360, 360), "deg"));
  return r;
}

std::optional<world::IrregularSeaParams> parse_irregular(TableReader w) {
  if (!w.present()) return std::nullopt;
  world::IrregularSeaParams p;
  const std::string kind = w.choice_or("spectrum", kSpectra, "jonswap");
  p.spectrum.kind = world::spectrum_kind_from_name(kind);
  p.spectrum.significant_height = w.number("significant_height_m", Range::open_closed(0, 20), "m");
  p.spectrum.peak_period = w.number("peak_period_s", Range::closed(1, 30), "s");
  if (p.spectrum.kind == world::SpectrumKind::Jonswap) {
    p.spectrum.gamma = w.number_or("gamma", p.spectrum.gamma, Range::closed(1, 10), "");
    p.spectrum.sigma_low = w.number_or("sigma_low", p.spectrum.sigma_low, Range::open_closed(0, 0.5), "");
    p.spectrum.sigma_high = w.number_or("sigma_high", p.spectrum.sigma_high, Range::open_closed(0, 0.5), "");
  }
  p.direction = common::deg_to_rad(w.number_or("direction_deg", 0.0, Range::closed(-360, 360), "deg"));
  p.components = static_cast<int>(w.integer_or("components", p.components, 1, 10000));
  p.omega_min_factor = w.number_or("omega_min_factor", p.omega_min_factor, Range::open_closed(0, 1), "");
  p.omega_max_factor = w.number_or("omega_max_factor", p.omega_max_factor, Range::closed(1, 20), "");
  return p;
}

}  // namespace

EnvironmentConfig parse_environment(TableReader section) {
  EnvironmentConfig e;
  if (!section.present()) return e;
  e.wave_update_rate = section.number_or("wave_update_rate_hz", 0.0, Range::closed(0, 1000), "Hz");
  e.params.current = parse_current(section.section("current"));
  TableReader waves = section.section("waves");
  for (TableReader w : waves.array_of_tables("regular")) e.params.waves.regular.push_back(parse_regular(w));
  e.params.waves.irregular = parse_irregular(waves.section("irregular"));
  TableReader hull = section.section("hull");
  e.params.hull.stations = static_cast<int>(hull.integer_or("stations", e.params.hull.stations, 2, 1000));
  e.params.hull.x_center = hull.number_or("x_center_m", 0.0, Range::closed(-10, 10), "m");
  return e;
}

void write_environment(const EnvironmentConfig& e, TomlWriter& out) {
  // Still water with the defaults: no section. A still-water section that sets the wave update rate
  // or the hull is written out, so that the copy reloads to the same configuration.
  if (e.still_water() && e.wave_update_rate == 0.0 && e.params.hull == world::HullStripParams{}) return;
  const world::EnvironmentParams& p = e.params;
  out.table("environment");
  out.number("wave_update_rate_hz", e.wave_update_rate);
  if (p.current) {
    const world::CurrentParams defaults;
    write_process(p.current->speed, defaults.speed, kSpeed, "environment.current.speed", out);
    write_process(p.current->direction, defaults.direction, kDirection, "environment.current.direction", out);
    write_process(p.current->vertical, defaults.vertical, kVertical, "environment.current.vertical", out);
    for (const auto& q : p.current->profile) {
      out.array_table("environment.current.profile");
      out.number("depth_m", q.depth);
      out.number("speed_factor", q.speed_factor);
      out.raw("direction_offset_deg", common::format_degrees_exact(q.direction_offset));
    }
  }
  for (const auto& r : p.waves.regular) {
    out.array_table("environment.waves.regular");
    out.number("amplitude_m", r.amplitude);
    out.number("period_s", r.period);
    out.raw("direction_deg", common::format_degrees_exact(r.direction));
    out.raw("phase_deg", common::format_degrees_exact(r.phase));
  }
  if (const auto& w = p.waves.irregular) {
    out.table("environment.waves.irregular");
    const bool jonswap = w->spectrum.kind == world::SpectrumKind::Jonswap;
    out.string("spectrum", jonswap ? "jonswap" : "pierson_moskowitz");
    out.number("significant_height_m", w->spectrum.significant_height);
    out.number("peak_period_s", w->spectrum.peak_period);
    if (jonswap) {
      out.number("gamma", w->spectrum.gamma);
      out.number("sigma_low", w->spectrum.sigma_low);
      out.number("sigma_high", w->spectrum.sigma_high);
    }
    out.raw("direction_deg", common::format_degrees_exact(w->direction));
    out.integer("components", w->components);
    out.number("omega_min_factor", w->omega_min_factor);
    out.number("omega_max_factor", w->omega_max_factor);
  }
  out.table("environment.hull");
  out.integer("stations", p.hull.stations);
  out.number("x_center_m", p.hull.x_center);
}

}  // namespace divesim::scenario::sections
