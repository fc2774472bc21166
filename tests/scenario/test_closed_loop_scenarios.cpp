// The thesis' issue-3 scenarios in closed loop on the full 6-DOF simulation, against the bands of
// docs/model.md §3-4; and the [control]/[reference] sections' error messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/input_error.hpp"
#include "common/units.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "telemetry/metrics.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

telemetry::Telemetry run(const scenario::Scenario& s) {
  Simulation sim(s);
  EXPECT_EQ(sim.run(), RunStatus::Finished) << s.name << ": " << sim.telemetry().stop_reason;
  return sim.take_telemetry();
}

scenario::Scenario shipped(const std::string& name) {
  return scenario::load_scenario(testing::shipped_scenario(name));
}

telemetry::RunMetrics metrics_of(const scenario::Scenario& s, const telemetry::Telemetry& t) {
  return telemetry::compute_metrics(t, s.actuators.limits.stern.angle_limit);
}

// Peak-to-peak depth over the last third of the run [m].
double late_depth_swing(const telemetry::Telemetry& t) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 2 * t.samples.size() / 3; k < t.samples.size(); ++k) {
    lo = std::min(lo, t.samples[k].z);
    hi = std::max(hi, t.samples[k].z);
  }
  return hi - lo;
}

std::size_t signal(const telemetry::Telemetry& t, const std::string& name) {
  const auto it = std::find(t.signal_names.begin(), t.signal_names.end(), name);
  EXPECT_NE(it, t.signal_names.end()) << name;
  return static_cast<std::size_t>(it - t.signal_names.begin());
}

TEST(ClosedLoopScenarios, FuzzyMracTenMetresAtHalfAMetrePerSecond) {
  // Band: t90 in [250, 400] s (docs/model.md §3b: 323 s); no overshoot, no steady error with W = B.
  const scenario::Scenario s = shipped("fuzzy_mrac_10m");
  const telemetry::Telemetry t = run(s);
  const telemetry::RunMetrics m = metrics_of(s, t);
  ASSERT_TRUE(m.depth);
  EXPECT_GE(m.depth->rise_time, 250.0);
  EXPECT_LE(m.depth->rise_time, 400.0);
  EXPECT_LT(m.depth->settling_time_5, 500.0);  // the thesis: "within 500 s"
  EXPECT_LT(m.depth->overshoot, 1.0);
  EXPECT_LT(std::abs(m.depth->steady_state_error), 0.02);
  EXPECT_LT(m.pitch_excursion, common::deg_to_rad(8.5));  // never asks for more than the fin can hold
  EXPECT_NEAR(m.final_speed, 0.5, 0.005);                 // the speed hold keeps the thesis' speed
  EXPECT_EQ(t.controller, "fuzzy_mrac");
}

TEST(ClosedLoopScenarios, FuzzyMracWithTheThesisBuoyancyKeepsItsOffset) {
  // W - B = 22.4 N and no integral action in either loop: a steady offset of +0.1 ... +0.35 m
  // ([D-sim] +0.18 to +0.25 m; the thesis' "+-0.26 m").
  const scenario::Scenario s = shipped("fuzzy_mrac_10m_heavy");
  const telemetry::RunMetrics m = metrics_of(s, run(s));
  const double offset = m.final_depth - 15.0;
  EXPECT_GE(offset, 0.1);
  EXPECT_LE(offset, 0.35);
}

TEST(ClosedLoopScenarios, BacksteppingThreeMetresTakesWhatThePhysicsAllows) {
  // Band: t90 in [55, 100] s (3 m at <= 0.05 m/s cannot take less than 60 s; the thesis'
  // "about 10 s" is impossible), and no limit cycle with the corrected gains.
  const scenario::Scenario s = shipped("backstepping_3m");
  const telemetry::Telemetry t = run(s);
  const telemetry::RunMetrics m = metrics_of(s, t);
  EXPECT_GE(m.depth->rise_time, 55.0);
  EXPECT_LE(m.depth->rise_time, 100.0);
  EXPECT_LT(m.depth->overshoot, 5.0);
  EXPECT_LT(late_depth_swing(t), 0.005);
  EXPECT_LT(std::abs(m.depth->steady_state_error), 0.005);
}

TEST(ClosedLoopScenarios, BacksteppingWithTheThesisGainLimitCycles) {
  const scenario::Scenario s = shipped("backstepping_3m_thesis");
  const telemetry::Telemetry t = run(s);
  EXPECT_GT(late_depth_swing(t), 0.3);  // model.md §3c: +-0.3 m around the set-point
  EXPECT_GT(metrics_of(s, t).stern_saturated_fraction, 0.5);
}

TEST(ClosedLoopScenarios, BacksteppingAtOnePointFiveMetresPerSecond) {
  const scenario::Scenario s = shipped("backstepping_3m_1p5");
  const telemetry::Telemetry t = run(s);
  const telemetry::RunMetrics m = metrics_of(s, t);
  EXPECT_LT(m.depth->rise_time, 40.0);
  EXPECT_LT(m.depth->overshoot, 5.0);
  EXPECT_LT(late_depth_swing(t), 0.005);
  const scenario::Scenario thesis = shipped("backstepping_3m_thesis_1p5");
  EXPECT_GT(late_depth_swing(run(thesis)), 0.3);
}

TEST(ClosedLoopScenarios, FuzzyMracAtOnePointFiveMetresPerSecond) {
  // model.md §3b scaling for U >= 1.5 m/s (Theta = 20 deg): no longer fin-limited. The floor is
  // kinematic: 9 m at most U sin(20 deg) = 0.51 m/s takes 17.6 s; at 0.5 m/s the same dive takes 323 s.
  const scenario::Scenario s = shipped("fuzzy_mrac_10m_1p5");
  const telemetry::RunMetrics m = metrics_of(s, run(s));
  ASSERT_TRUE(m.depth);
  EXPECT_GE(m.depth->rise_time, 17.6);
  EXPECT_LE(m.depth->rise_time, 100.0);
  EXPECT_LT(m.depth->overshoot, 2.0);
  EXPECT_LT(std::abs(m.depth->steady_state_error), 0.02);
  EXPECT_LT(m.pitch_excursion, common::deg_to_rad(20.5));
  EXPECT_NEAR(m.final_speed, 1.5, 0.01);
}

TEST(ClosedLoopScenarios, PlainMitRuleSwingsAtOnePointFiveWhereTheNormalisedRuleSettles) {
  // The thesis' amplitude/gain sensitivity of the MIT rule: with the 0.5 m/s gains, at 1.5 m/s (nine
  // times the fin authority) 0.5 rad is reachable, but the plain rule swings far past it, while the
  // normalised rule of model.md §3a settles with the same gains and command.
  const scenario::Scenario mit = shipped("mrac_pitch_0p5rad_1p5");
  ASSERT_EQ(mit.control->controller, "mrac_mit");
  const telemetry::RunMetrics m_mit = metrics_of(mit, run(mit));
  ASSERT_TRUE(m_mit.pitch);
  EXPECT_LT(m_mit.pitch->rise_time, 30.0);  // reachable at this speed ...
  EXPECT_GT(m_mit.pitch->overshoot, 50.0);  // ... but not held
  EXPECT_TRUE(std::isnan(m_mit.pitch->settling_time_5));

  scenario::Scenario normalised = mit;
  normalised.control->controller = "mrac_normalised";
  const telemetry::RunMetrics m_n = metrics_of(normalised, run(normalised));
  EXPECT_LT(m_n.pitch->overshoot, 10.0);
  EXPECT_LT(m_n.pitch->settling_time_5, 40.0);
  EXPECT_LT(std::abs(m_n.pitch->steady_state_error), common::deg_to_rad(0.1));
  EXPECT_EQ(m_n.stern_time_saturated, 0.0);
}

TEST(ClosedLoopScenarios, DepthProfileRampsAreTrackedWithoutLag) {
  // Ramps pass dz_d/dt to the controller, so backstepping follows them; the metrics measure the
  // last ramp (14 -> 25 m at 0.1 m/s from 650 s) from where it began.
  const scenario::Scenario s = shipped("depth_profile");
  const telemetry::RunMetrics m = metrics_of(s, run(s));
  ASSERT_TRUE(m.depth);
  EXPECT_NEAR(m.depth->step_time, 650.0, 0.11);
  EXPECT_NEAR(m.depth->initial, 14.0, 0.05);
  EXPECT_EQ(m.depth->target, 25.0);
  // 90 % of the 11 m ramp, which itself takes 110 s: reached with at most a few seconds of lag.
  EXPECT_GT(m.depth->rise_time, 0.9 * 110.0 - 1.0);
  EXPECT_LT(m.depth->rise_time, 0.9 * 110.0 + 5.0);
  EXPECT_LT(m.depth->overshoot, 5.0);
  EXPECT_LT(std::abs(m.depth->steady_state_error), 0.01);
  EXPECT_LT(m.depth->rms_error, 1.0);  // dominated by the 6 m step at 450 s
  EXPECT_NEAR(m.depth->max_error, 6.0, 0.05);
}

TEST(ClosedLoopScenarios, AdaptiveBacksteppingRemovesTheMismatchOffset) {
  // Set A hull, 200 N payload, controller model Set B with M_uw +50 %: the fixed model settles
  // about 0.1 m off, the adaptive law removes it.
  const scenario::Scenario adaptive = shipped("backstepping_mismatch");
  ASSERT_EQ(adaptive.control->controller, "backstepping_adaptive");
  const telemetry::Telemetry ta = run(adaptive);
  const telemetry::RunMetrics ma = metrics_of(adaptive, ta);
  EXPECT_LT(std::abs(ma.final_depth - 20.0), 0.01);
  EXPECT_LT(ma.depth->settling_time_5, 80.0);

  scenario::Scenario fixed = adaptive;
  fixed.control->controller = "backstepping";  // same (wrong) nominal model, no adaptation
  const telemetry::RunMetrics mf = metrics_of(fixed, run(fixed));
  EXPECT_GT(std::abs(mf.final_depth - 20.0), 0.05);
  // The estimate of the constant moment moved away from its initial 0.
  EXPECT_GT(std::abs(ta.samples.back().signals[signal(ta, "hat_M_0[N m]")]), 1.0);
}

TEST(ClosedLoopScenarios, MracHalfRadianIsFinLimitedOnTheCorrectedModel) {
  // model.md §3a/§4: the 0.5 rad of the thesis' Fig. 3.3 is out of reach at 0.5 m/s; the pitch
  // stops near 8.5 deg with the stern plane at its stop and the adaptation frozen.
  const scenario::Scenario s = shipped("mrac_pitch_0p5rad");
  const telemetry::Telemetry t = run(s);
  const telemetry::RunMetrics m = metrics_of(s, t);
  ASSERT_TRUE(m.pitch);
  EXPECT_NEAR(common::rad_to_deg(m.final_pitch), 8.5, 0.4);
  EXPECT_GT(m.stern_saturated_fraction, 0.9);
  const std::size_t adapting = signal(t, "adapting[-]"), v1 = signal(t, "vartheta1[-]");
  EXPECT_EQ(t.samples.back().signals[adapting], 0.0);
  EXPECT_EQ(t.samples.back().signals[v1], t.samples[t.samples.size() / 2].signals[v1]);  // frozen
  const scenario::Scenario down = shipped("mrac_pitch_minus1rad");
  EXPECT_NEAR(common::rad_to_deg(metrics_of(down, run(down)).final_pitch), -8.5, 0.4);
}

TEST(ClosedLoopScenarios, MracReachesTheCommandOnTheThesisPrintedPlant) {
  // The thesis' Figs. 3.3/3.4 appear when the plant is its printed transfer function.
  for (const auto& [name, target] :
       {std::pair{"mrac_pitch_0p5rad_thesis_tf", 0.5}, std::pair{"mrac_pitch_minus1rad_thesis_tf", -1.0}}) {
    const scenario::Scenario s = shipped(name);
    EXPECT_EQ(s.physics.plant, "thesis_tf");
    const telemetry::RunMetrics m = metrics_of(s, run(s));
    EXPECT_NEAR(m.final_pitch, target, 0.01 * std::abs(target)) << name;
    EXPECT_LT(m.pitch->settling_time_2, 90.0) << name;
    EXPECT_EQ(m.stern_time_saturated, 0.0) << name;  // a few degrees of fin are plenty for that plant
  }
}

TEST(ClosedLoopScenarios, DefaultIsTheFuzzyMracDive) {
  const scenario::Scenario s = shipped("default");
  ASSERT_TRUE(s.control);
  EXPECT_EQ(s.control->controller, "fuzzy_mrac");
  ASSERT_EQ(s.reference.depth.size(), 1u);
  EXPECT_EQ(s.reference.depth[0].depth - s.initial.state.eta[2], 10.0);
}

TEST(ClosedLoopScenarios, ReferenceRampsAndControllerRate) {
  // A ramp reference at 0.02 m/s, the pid updating at 10 Hz under a 50 Hz command tick.
  const std::string text =
      "name = \"ramp\"\nduration_s = 900\n[vehicle]\nfile = \"vehicles/infante.toml\"\ngravity_m_s2 = 9.80\n"
      "[physics]\nplant = \"rk4\"\noutput_rate_hz = 50\n[initial]\nposition_m = [0, 0, 10]\nvelocity_m_s = "
      "[0.5, 0, 0]\n"
      "[control]\ncontroller = \"pid\"\nrate_hz = 10\n"
      "[reference]\nspeed_m_s = 0.5\n[[reference.depth]]\nt_s = 100\ndepth_m = 16\nrate_m_s = 0.02\n";
  const scenario::Scenario s = scenario::parse_scenario(text, "ramp.toml", testing::assets_dir());
  EXPECT_EQ(s.control->control_ticks_per_update, 5);
  const telemetry::Telemetry t = run(s);
  for (const auto& sample : t.samples) {
    // The telemetry shows the reference the controller last saw: at its last 10 Hz update.
    const auto tick = static_cast<long>(std::lround(sample.t / 0.02));
    const double seen = static_cast<double>(tick - tick % 5) * 0.02;
    if (seen < 100.0) {
      EXPECT_EQ(sample.depth_ref, 10.0);
    } else if (seen <= 400.0) {
      EXPECT_NEAR(sample.depth_ref, 10.0 + 0.02 * (seen - 100.0), 1e-9);
    } else {
      EXPECT_EQ(sample.depth_ref, 16.0);
    }
  }
  EXPECT_NEAR(t.samples.back().z, 16.0, 0.05);
  // One sample per control tick: the stern command changes only on every fifth (10 Hz of 50 Hz).
  std::size_t changes = 0;
  for (std::size_t k = 1; k < t.samples.size(); ++k)
    if (t.samples[k].stern_cmd != t.samples[k - 1].stern_cmd) {
      ++changes;
      EXPECT_EQ(k % 5, 0u) << k;
    }
  EXPECT_GT(changes, 1000u);
  EXPECT_EQ(t.gains.at("K_pz"), 0.06);
}

std::vector<std::string> errors(const std::string& text) {
  try {
    scenario::parse_scenario(text, "x.toml", testing::assets_dir());
  } catch (const common::InputError& e) {
    return e.messages();
  }
  return {};
}

const std::string kClosed =
    "name = \"x\"\n"                 // 1
    "duration_s = 60\n"              // 2
    "[physics]\n"                    // 3
    "control_rate_hz = 50\n"         // 4
    "[initial]\n"                    // 5
    "position_m = [0, 0, 20]\n"      // 6
    "[control]\n"                    // 7
    "controller = \"fuzzy_mrac\"\n"  // 8
    "[control.params]\n"             // 9
    "outer.error_scale = 3.0\n"      // 10
    "[reference]\n"                  // 11
    "[[reference.depth]]\n"          // 12
    "t_s = 0\n"                      // 13
    "depth_m = 25\n";                // 14

std::string closed_with(const std::string& from, const std::string& to) {
  std::string text = kClosed;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string only_error(const std::string& text) {
  const auto e = errors(text);
  EXPECT_EQ(e.size(), 1u) << (e.empty() ? "no error" : e.front());
  return e.empty() ? "" : e.front();
}

TEST(ClosedLoopScenarioErrors, TheValidOneLoads) {
  EXPECT_TRUE(errors(kClosed).empty());
}

TEST(ClosedLoopScenarioErrors, UnknownControllerSuggestsTheClosest) {
  EXPECT_EQ(
      only_error(closed_with("\"fuzzy_mrac\"", "\"fuzy_mrac\"")),
      "x.toml:8:1: key 'control.controller': unknown controller 'fuzy_mrac'; did you mean 'fuzzy_mrac'? "
      "(`divesim controllers` lists them)");
}

TEST(ClosedLoopScenarioErrors, ParametersAreCheckedAgainstTheControllersOwnList) {
  const std::string unknown = only_error(closed_with("outer.error_scale", "outer.eror_scale"));
  EXPECT_NE(
      unknown.find(
          "x.toml:10:7: key 'control.params.outer.eror_scale': unknown key; did you mean 'error_scale'?"),
      std::string::npos)
      << unknown;
  const std::string range = only_error(closed_with("outer.error_scale = 3.0", "outer.error_scale = -3.0"));
  EXPECT_NE(range.find("x.toml:10:"), std::string::npos) << range;
  EXPECT_NE(range.find("key 'control.params.outer.error_scale': expected a number in [0.01, 1000] m, got -3"),
            std::string::npos)
      << range;
  const std::string flag =
      only_error(closed_with("outer.error_scale = 3.0", "inner.freeze_when_saturated = 0.5"));
  EXPECT_NE(flag.find("key 'control.params.inner.freeze_when_saturated'"), std::string::npos) << flag;
  EXPECT_NE(flag.find("expected 0 or 1"), std::string::npos) << flag;
}

TEST(ClosedLoopScenarioErrors, CrossSectionChecks) {
  EXPECT_NE(only_error(closed_with("\"fuzzy_mrac\"\n[control.params]\nouter.error_scale = 3.0", "\"fuzzy\""))
                .find("only turns depth into a pitch command"),
            std::string::npos);
  EXPECT_NE(only_error(closed_with("[[reference.depth]]\nt_s = 0\ndepth_m = 25\n", ""))
                .find("needs at least one [[reference.depth]] entry"),
            std::string::npos);
  EXPECT_NE(
      only_error(closed_with("controller = \"fuzzy_mrac\"\n", "controller = \"fuzzy_mrac\"\nrate_hz = 15\n"))
          .find("key 'control.rate_hz': expected physics.control_rate_hz = 50 Hz divided by it to be a whole "
                "number"),
      std::string::npos);
  EXPECT_NE(only_error(kClosed + "[[schedule]]\nt_s = 0\nstern_deg = 5\n").find("commands the stern plane"),
            std::string::npos);
  const std::string open_loop_reference =
      "name = \"x\"\nduration_s = 60\n[initial]\nposition_m = [0, 0, 20]\n[reference]\nspeed_m_s = 0.5\n";
  EXPECT_NE(only_error(open_loop_reference).find("a reference needs a [control] section"), std::string::npos);
  EXPECT_NE(only_error(closed_with("t_s = 0\ndepth_m = 25", "t_s = 0\ndepth_m = 25\nrate_m_s = 0"))
                .find("key 'reference.depth[0].rate_m_s': expected a number in (0, 10] m/s, got 0"),
            std::string::npos);
}

}  // namespace
}  // namespace divesim::sim
