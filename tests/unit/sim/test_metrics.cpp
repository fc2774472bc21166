// Metrics on synthetic signals whose answers are known in closed form.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "telemetry/metrics.hpp"

namespace divesim::sim {
namespace {

struct Series {
  std::vector<double> t, y, r;
};

// First-order response to a step of height h at t0: y = h (1 - exp(-(t - t0)/tau)).
Series first_order(double h, double tau, double t0, double duration, double dt) {
  Series s;
  for (double t = 0; t <= duration + 1e-9; t += dt) {
    s.t.push_back(t);
    s.r.push_back(t >= t0 ? h : 0.0);
    s.y.push_back(t >= t0 ? h * (1.0 - std::exp(-(t - t0) / tau)) : 0.0);
  }
  return s;
}

TEST(Metrics, FirstOrderStepHasTheTextbookFigures) {
  const double tau = 10.0, dt = 0.001;
  const auto s = first_order(3.0, tau, 5.0, 200.0, dt);
  const telemetry::StepResponse m = telemetry::step_response(s.t, s.y, s.r);
  EXPECT_NEAR(m.step_time, 5.0, 1e-9);
  EXPECT_NEAR(m.initial, 0.0, 1e-12);
  EXPECT_NEAR(m.target, 3.0, 1e-12);
  EXPECT_NEAR(m.rise_time, tau * std::log(10.0), 2 * dt);        // 90 %: t = tau ln 10
  EXPECT_NEAR(m.settling_time_5, tau * std::log(20.0), 2 * dt);  // 5 %: tau ln 20
  EXPECT_NEAR(m.settling_time_2, tau * std::log(50.0), 2 * dt);  // 2 %: tau ln 50
  EXPECT_NEAR(m.overshoot, 0.0, 1e-12);
  EXPECT_NEAR(m.steady_state_error, 0.0, 1e-6);
  // integral of h e^{-t/tau}, plus the trapezoid across the sampled jump (half of h dt)
  EXPECT_NEAR(m.iae, 3.0 * tau + 0.5 * 3.0 * dt, 1e-5);
  // integral of (h e^{-t/tau})^2 = h^2 tau / 2 over the 200 s run; the largest error is the step itself
  EXPECT_NEAR(m.rms_error, std::sqrt(9.0 * tau / 2.0 / 200.0), 1e-4);
  EXPECT_DOUBLE_EQ(m.max_error, 3.0);
}

// A profile: a step, a hold, then a ramp 5 -> 15 m at 0.1 m/s from t = 100 s, followed by a first-order
// lag (tau = 5 s). The last manoeuvre is the ramp, measured from where it began: the lag is
// y = a (s - tau (1 - e^{-s/tau})), so 90 % of the 10 m is reached at s - tau + tau e^{-s/tau} = 90,
// s = 95.0 s. Measured from the ramp's end (its last change) the figures would compare the vehicle
// with itself.
TEST(Metrics, RampIsMeasuredFromWhereItBegan) {
  const double dt = 0.01, tau = 5.0;
  Series s;
  double y = 0.0;
  for (int k = 0; k <= 40000; ++k) {
    const double t = k * dt;
    const double r = t < 10.0 ? 0.0 : (t < 100.0 ? 5.0 : std::min(15.0, 5.0 + 0.1 * (t - 100.0)));
    if (k > 0) y += (s.r.back() - y) * (1.0 - std::exp(-dt / tau));  // exact for a held input
    s.t.push_back(t);
    s.r.push_back(r);
    s.y.push_back(y);
  }
  const telemetry::StepResponse m = telemetry::step_response(s.t, s.y, s.r);
  EXPECT_NEAR(m.step_time, 100.0, 1.5 * dt);
  EXPECT_NEAR(m.initial, 5.0, 1e-6);
  EXPECT_DOUBLE_EQ(m.target, 15.0);
  EXPECT_NEAR(m.rise_time, 95.0, 0.05);
  EXPECT_NEAR(m.overshoot, 0.0, 1e-9);
  // During the ramp the lag settles to a tau = 0.5 m error; the step at 10 s gives the maximum.
  EXPECT_NEAR(m.max_error, 5.0, 1e-9);
  EXPECT_GT(m.rms_error, 0.0);
}

TEST(Metrics, UnderdampedOvershootMatchesTheDampingRatio) {
  // Second-order step response: overshoot = exp(-zeta pi / sqrt(1 - zeta^2)).
  const double zeta = 0.3, wn = 0.5, dt = 0.001;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  Series s;
  for (double t = 0; t <= 300.0; t += dt) {
    s.t.push_back(t);
    s.r.push_back(-10.0);  // a step downwards: overshoot still counts along the step
    s.y.push_back(-10.0 *
                  (1.0 - std::exp(-zeta * wn * t) *
                             (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t))));
  }
  s.y[0] = 0.0;
  s.r[0] = 0.0;  // the reference steps at t = dt
  const telemetry::StepResponse m = telemetry::step_response(s.t, s.y, s.r);
  EXPECT_NEAR(m.overshoot, 100.0 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)), 0.01);
  EXPECT_GT(m.settling_time_2, m.settling_time_5);
}

TEST(Metrics, SteadyOffsetAndNeverSettling) {
  auto s = first_order(10.0, 5.0, 0.0, 300.0, 0.01);
  for (auto& y : s.y) y *= 0.97;  // settles 0.3 m short: inside 5 %, outside 2 %
  const telemetry::StepResponse m = telemetry::step_response(s.t, s.y, s.r, 30.0);
  EXPECT_NEAR(m.steady_state_error, 0.3, 1e-6);
  EXPECT_TRUE(std::isfinite(m.settling_time_5));
  EXPECT_TRUE(std::isnan(m.settling_time_2));
  for (auto& y : s.y) y *= 0.5;  // never reaches 90 %
  EXPECT_TRUE(std::isnan(telemetry::step_response(s.t, s.y, s.r).rise_time));
}

TEST(Metrics, TravelAndTimeAtTheLimit) {
  const std::vector<double> t{0, 1, 2, 3, 4, 5};
  const std::vector<double> stern{0.0, 0.2, 0.436332, 0.436332, -0.1, 0.0};
  EXPECT_NEAR(telemetry::actuator_travel(stern), 0.436332 + 0.536332 + 0.1, 1e-12);
  EXPECT_NEAR(telemetry::time_at_limit(t, stern, 0.436332), 2.0, 1e-12);  // samples 2 and 3, one second each
  EXPECT_THROW(telemetry::step_response(std::vector<double>{0, 0}, std::vector<double>{0, 1},
                                        std::vector<double>{1, 1}),
               std::invalid_argument);
}

telemetry::Telemetry synthetic_dive(bool complete) {
  telemetry::Telemetry tel;
  tel.scenario = "quote\"d";
  tel.controller = "fuzzy_mrac";
  tel.complete = complete;
  for (int k = 0; k <= 1000; ++k) {
    telemetry::Sample s;
    s.t = k * 0.5;
    s.depth_ref = 10.0;
    s.z = 10.0 * (1.0 - std::exp(-s.t / 50.0));
    s.pitch = -0.1 * std::exp(-s.t / 50.0);
    s.pitch_cmd = s.pitch;
    s.stern = k < 100 ? 0.436332 : 0.0;
    s.u = 0.5;
    tel.samples.push_back(s);
  }
  return tel;
}

// The "key": value pairs of metrics.json in the order written, the nested step figures' included
// (an object's own line has the value "{"); the value without its trailing comma.
std::vector<std::pair<std::string, std::string>> json_fields(const std::string& json) {
  std::vector<std::pair<std::string, std::string>> fields;
  std::istringstream in(json);
  std::string line;
  while (std::getline(in, line)) {
    const auto open = line.find('"');
    const auto colon = open == std::string::npos ? open : line.find("\": ", open + 1);
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 3);
    if (!value.empty() && value.back() == ',') value.pop_back();
    fields.emplace_back(line.substr(open + 1, colon - open - 1), value);
  }
  return fields;
}

// The shortest text that reads back to exactly v (std::to_chars), null for NaN.
std::string shortest(double v) {
  if (std::isnan(v)) return "null";
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

TEST(Metrics, FromTelemetryPicksTheDepthStepAndWritesStableJson) {
  const telemetry::RunMetrics m = telemetry::compute_metrics(synthetic_dive(true), 0.436332);
  ASSERT_TRUE(m.depth.has_value());
  EXPECT_FALSE(m.pitch.has_value());
  EXPECT_NEAR(m.depth->rise_time, 50.0 * std::log(10.0), 0.5);
  EXPECT_NEAR(m.pitch_excursion, 0.1, 1e-12);
  EXPECT_NEAR(m.stern_time_saturated, 50.0, 1e-9);
  EXPECT_NEAR(m.stern_saturated_fraction, 0.1, 1e-9);
  EXPECT_NEAR(m.stern_travel, 0.436332, 1e-12);

  const std::string json = telemetry::metrics_json(m);
  // Stable bytes: the keys in their fixed order, each number the shortest text that reads back to
  // exactly the figure computed (no rounding, no run-dependent formatting).
  const telemetry::StepResponse& d = *m.depth;
  const std::vector<std::pair<std::string, std::string>> expected_fields = {
      {"scenario", "\"quote\\\"d\""},
      {"controller", "\"fuzzy_mrac\""},
      {"complete", "true"},
      {"duration_s", shortest(m.duration)},
      {"depth", "{"},
      {"step_time_s", shortest(d.step_time)},
      {"initial_m", shortest(d.initial)},
      {"target_m", shortest(d.target)},
      {"rise_time_t90_s", shortest(d.rise_time)},
      {"settling_time_5pct_s", shortest(d.settling_time_5)},
      {"settling_time_2pct_s", shortest(d.settling_time_2)},
      {"overshoot_pct", shortest(d.overshoot)},
      {"steady_state_error_m", shortest(d.steady_state_error)},
      {"iae_m_s", shortest(d.iae)},
      {"rms_error_m", shortest(d.rms_error)},
      {"max_error_m", shortest(d.max_error)},
      {"pitch_min_rad", shortest(m.pitch_min)},
      {"pitch_max_rad", shortest(m.pitch_max)},
      {"pitch_excursion_rad", shortest(m.pitch_excursion)},
      {"stern_travel_rad", shortest(m.stern_travel)},
      {"stern_time_saturated_s", shortest(m.stern_time_saturated)},
      {"stern_saturated_fraction", shortest(m.stern_saturated_fraction)},
      {"final_depth_m", shortest(m.final_depth)},
      {"final_pitch_rad", shortest(m.final_pitch)},
      {"final_speed_m_s", shortest(m.final_speed)},
  };
  EXPECT_EQ(json_fields(json), expected_fields) << json;
  EXPECT_NE(json.find("\"scenario\": \"quote\\\"d\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"rise_time_t90_s\": 115."), std::string::npos) << json;
  EXPECT_NE(json.find("\"complete\": true"), std::string::npos);
  EXPECT_EQ(json.find("nan"), std::string::npos);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.substr(json.size() - 2), "}\n");

  // Open-loop pitch tracking (no depth reference): pitch figures instead; NaN becomes null.
  telemetry::Telemetry pitch_only = synthetic_dive(false);
  for (auto& s : pitch_only.samples) {
    s.depth_ref = std::nan("");
    s.pitch_cmd = 0.1;
    s.pitch = 0.01;  // never gets there
  }
  const telemetry::RunMetrics p = telemetry::compute_metrics(pitch_only, 0.436332);
  EXPECT_FALSE(p.depth.has_value());
  ASSERT_TRUE(p.pitch.has_value());
  const std::string pj = telemetry::metrics_json(p);
  EXPECT_NE(pj.find("\"rise_time_t90_s\": null"), std::string::npos) << pj;
  EXPECT_NE(pj.find("\"complete\": false"), std::string::npos);
}

}  // namespace
}  // namespace divesim::sim
