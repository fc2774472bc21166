// What ships in assets/scenarios: every file loads, its resolved copy reloads to the same scenario,
// the thesis' chapter-2 studies behave as the physics says (docs/model.md §2.5, §4), and the closed-loop
// turn under depth control turns, rolls and holds its depths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/units.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "telemetry/run_summary.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

std::vector<std::filesystem::path> shipped() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(testing::assets_dir() / "scenarios")) {
    if (e.path().extension() == ".toml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string csv(const telemetry::Telemetry& t) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(t, out);
  return out.str();
}

telemetry::Telemetry run(const scenario::Scenario& s) {
  Simulation sim(s);
  EXPECT_EQ(sim.run(), RunStatus::Finished) << s.name << ": " << sim.telemetry().stop_reason;
  return sim.take_telemetry();
}

telemetry::Telemetry run(const std::string& name) {
  return run(scenario::load_scenario(testing::shipped_scenario(name)));
}

std::string without_comments(const std::string& toml) {
  std::istringstream in(toml);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) != 0) out += line + "\n";
  }
  return out;
}

TEST(ShippedScenarios, TheChapterTwoSetIsThere) {
  std::vector<std::string> names;
  for (const auto& f : shipped()) names.push_back(f.stem().string());
  for (const char* expected :
       {"default", "neutral_hold", "rudder_turn", "stern_minus28_6", "stern_minus86", "stern_plus40",
        "stern_plus86", "stern_plus40_fixed_thrust", "stern_minus28_6_fixed_thrust"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(ShippedScenarios, EveryOneLoadsAndDescribesItself) {
  const auto files = shipped();
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const scenario::Scenario s = scenario::load_scenario(f);
    EXPECT_EQ(s.name, f.stem().string());
    EXPECT_FALSE(s.description.empty());
    EXPECT_LT(s.description.size(), 120u);  // one line in `divesim scenarios`
    // The two shipped vehicles, one per model family (docs/vehicle-format.md).
    EXPECT_EQ(s.vehicle.params.name, s.vehicle.coefficients() ? "INFANTE" : "REMUS 100");
  }
}

TEST(ShippedScenarios, ResolvedCopyReloadsToTheSameScenario) {
  for (const auto& f : shipped()) {
    SCOPED_TRACE(f.string());
    const scenario::Scenario s = scenario::load_scenario(f);
    const std::string copy = scenario::scenario_to_toml(s);
    const scenario::Scenario again =
        scenario::parse_scenario(copy, "copy.toml", "/nonexistent");  // the vehicle path is absolute
    EXPECT_EQ(without_comments(scenario::scenario_to_toml(again)), without_comments(copy));
    EXPECT_EQ(again.initial.state.eta, s.initial.state.eta);
    EXPECT_EQ(again.initial.state.nu, s.initial.state.nu);
    EXPECT_EQ(again.actuators.limits.stern.angle_limit, s.actuators.limits.stern.angle_limit);
    ASSERT_EQ(again.schedule.size(), s.schedule.size());
    for (std::size_t i = 0; i < s.schedule.size(); ++i) {
      EXPECT_EQ(again.schedule[i].stern, s.schedule[i].stern);
      EXPECT_EQ(again.schedule[i].rudder, s.schedule[i].rudder);
      EXPECT_EQ(again.schedule[i].control_tick, s.schedule[i].control_tick);
    }
    EXPECT_EQ(again.control_ticks, s.control_ticks);
    EXPECT_EQ(again.vehicle.params.delta_weight, s.vehicle.params.delta_weight);
    EXPECT_EQ(again.vehicle.params.hydro.Z_uw, s.vehicle.params.hydro.Z_uw);
  }
  // And it reruns to the same bytes.
  const scenario::Scenario s = scenario::load_scenario(testing::shipped_scenario("rudder_turn"));
  EXPECT_EQ(
      csv(run(scenario::parse_scenario(scenario::scenario_to_toml(s), "rudder_turn.toml", "/nonexistent"))),
      csv(run(s)));
}

// The resolved copy of every shipped scenario loads back to an equal Scenario, member by member
// (Scenario::operator==; fuzz::scenario_difference names the first member that differs), so a
// value the writer drops, rounds or spells wrongly fails here, in the normal suite (tests/fuzz runs
// the same oracle on fuzzed scenarios).
TEST(ShippedScenarios, ResolvedCopyReloadsToAnEqualScenario) {
  for (const auto& f : shipped()) {
    SCOPED_TRACE(f.string());
    const scenario::Scenario s = scenario::load_scenario(f);
    // The same source name: the copy's vehicle path is absolute, so the directory is not used.
    const scenario::Scenario again =
        scenario::parse_scenario(scenario::scenario_to_toml(s), f.string(), "/nonexistent");
    EXPECT_EQ(fuzz::scenario_difference(s, again), "");
    EXPECT_TRUE(s == again);
  }
}

TEST(ShippedScenarios, NeutralHoldHoldsDepthPitchAndSpeed) {
  const telemetry::Telemetry t = run("neutral_hold");
  for (const telemetry::Sample& s : t.samples) {
    ASSERT_NEAR(s.z, 20.0, 1e-9) << s.t;
    ASSERT_NEAR(s.pitch, 0.0, 1e-9) << s.t;
    ASSERT_NEAR(s.u, 0.5, 1e-9) << s.t;
  }
}

TEST(ShippedScenarios, TheThesisSternPlaneStudiesAtHeldSpeedGiveTheLinearSteadyState) {
  // docs/model.md §2.5: at 0.5 m/s with the plane at its 25-degree stop, theta_ss about 8.6 degrees
  // (Set B) and |z_dot| about 0.050 m/s. The four studies hold 0.5 m/s with the speed hold; each
  // must settle within 10 % of both figures, diving for a positive plane and climbing for a negative one.
  const telemetry::Telemetry p40 = run("stern_plus40"), p86 = run("stern_plus86");
  const telemetry::Telemetry m28 = run("stern_minus28_6"), m86 = run("stern_minus86");
  for (const auto* t : {&p40, &p86, &m28, &m86}) {
    const telemetry::RunSummary r = telemetry::summarize(*t);
    const double sign = t == &p40 || t == &p86 ? 1.0 : -1.0;  // + dives (nose down), - climbs
    SCOPED_TRACE(t->scenario);
    EXPECT_NEAR(r.final_speed, 0.5, 0.005);
    EXPECT_NEAR(-sign * common::rad_to_deg(r.final_pitch), 8.6, 0.86);
    EXPECT_NEAR(sign * r.late_depth_rate, 0.050, 0.005);
    EXPECT_EQ(t->samples.back().speed_ref, 0.5);
  }
  // The actuator never goes past its 25-degree stop, so +40/+86 and -28.6/-86 fly identically.
  ASSERT_EQ(p40.samples.size(), p86.samples.size());
  for (std::size_t i = 0; i < p40.samples.size(); ++i) {
    ASSERT_EQ(p40.samples[i].z, p86.samples[i].z);
    ASSERT_EQ(m28.samples[i].z, m86.samples[i].z);
    ASSERT_LE(std::abs(p86.samples[i].stern), common::deg_to_rad(25.0) + 1e-15);
  }
}

TEST(ShippedScenarios, AtTheTrimThrustThePlanesDragSlowsTheVehicleAndTheDiveStops) {
  const telemetry::Telemetry p = run("stern_plus40_fixed_thrust"), m = run("stern_minus28_6_fixed_thrust");
  const telemetry::RunSummary sp = telemetry::summarize(p), sm = telemetry::summarize(m);
  EXPECT_GT(sp.depth_change, 0.2);
  EXPECT_LT(sp.depth_change, 1.0);
  EXPECT_LT(sp.min_pitch, common::deg_to_rad(-3.0));  // nose down
  EXPECT_LT(sm.depth_change, -0.2);
  EXPECT_GT(sm.depth_change, -1.0);
  EXPECT_GT(sm.max_pitch, common::deg_to_rad(3.0));  // nose up
  // The plane's drag slows the vehicle: thrust = (|X_uu| + |X_dsds| delta^2) u^2 gives 0.269 m/s at 25
  // degrees.
  const double delta = common::deg_to_rad(25.0);
  const double u_eq = std::sqrt(8.85 / (35.4 + 455.0 * delta * delta));
  EXPECT_NEAR(sp.final_speed, u_eq, 0.1 * u_eq);
  EXPECT_NEAR(sm.final_speed, u_eq, 0.1 * u_eq);
  EXPECT_TRUE(std::isnan(p.samples.back().speed_ref));
}

TEST(ShippedScenarios, ASpeedEntryHandsTheThrustToTheSpeedHoldAndAThrustEntryTakesItBack) {
  scenario::Scenario s = scenario::load_scenario(testing::shipped_scenario("neutral_hold"));
  s.schedule.front().thrust.reset();
  s.schedule.front().speed = 1.0;
  scenario::ScheduleEntry back;
  back.t = 200.0;
  back.control_tick = static_cast<std::int64_t>(std::llround(back.t / s.control_period()));
  back.thrust = 8.85;
  s.schedule.push_back(back);
  const telemetry::Telemetry t = run(s);
  const telemetry::Sample* at_199 = nullptr;
  for (const auto& sample : t.samples)
    if (sample.t <= 199.0) at_199 = &sample;
  ASSERT_NE(at_199, nullptr);
  EXPECT_NEAR(at_199->u, 1.0, 0.01);  // held: 0.5 -> 1 m/s
  EXPECT_EQ(at_199->speed_ref, 1.0);
  EXPECT_NEAR(at_199->thrust_cmd, 35.4, 1.0);  // -X_uu u^2 at 1 m/s
  EXPECT_EQ(t.samples.back().thrust_cmd, 8.85);
  EXPECT_TRUE(std::isnan(t.samples.back().speed_ref));
}

TEST(ShippedScenarios, RudderTurnCirclesToPortAtAboutNineteenMetres) {
  const telemetry::Telemetry t = run("rudder_turn");
  // Steady turn over the second half: radius = speed over yaw rate.
  double radius = 0, n = 0;
  for (const telemetry::Sample& s : t.samples) {
    if (s.t < 150) continue;
    ASSERT_LT(s.r, 0.0) << "positive rudder turns to port (N < 0)";
    radius += std::hypot(s.u, s.v) / std::abs(s.r);
    n += 1;
  }
  radius /= n;
  EXPECT_NEAR(radius, 19.0, 2.5);  // model.md §4
  const telemetry::RunSummary r = telemetry::summarize(t);
  EXPECT_GT(r.final_speed, 1.0);                 // 100 N drives it far past 0.5 m/s ...
  EXPECT_LT(r.final_speed, 1.68);                // ... toward sqrt(100/35.4), less the turn's drag
  EXPECT_LT(std::abs(r.late_depth_rate), 0.05);  // the buoyancy drift is mm/s to cm/s
  EXPECT_GT(std::abs(r.late_depth_rate), 0.001);
}

TEST(ShippedScenarios, TurnDepthHoldTurnsWithTheRudderRollsAndHoldsDepth) {
  const telemetry::Telemetry t = run("turn_depth_hold");
  const auto sample_at = [&](double time) {
    return *std::find_if(t.samples.begin(), t.samples.end(),
                         [&](const auto& s) { return s.t >= time - 1e-9; });
  };
  // Yaw unwrapped over the run, so a leg's heading change is a difference of two samples.
  std::vector<double> yaw{t.samples.front().yaw};
  for (std::size_t i = 1; i < t.samples.size(); ++i)
    yaw.push_back(yaw.back() + std::remainder(t.samples[i].yaw - t.samples[i - 1].yaw, 2.0 * M_PI));
  const auto yaw_at = [&](double time) { return yaw[static_cast<std::size_t>(std::lround(time * 10.0))]; };
  // Ten 30 s legs from 20 s: +20 deg of rudder turns to port (yaw decreasing), -20 deg back to starboard.
  for (int leg = 0; leg < 10; ++leg) {
    const double start = 20.0 + 30.0 * leg;
    const double turned = yaw_at(start + 30.0) - yaw_at(start);
    const double rudder = sample_at(start + 15.0).rudder;
    EXPECT_NEAR(std::abs(rudder), common::deg_to_rad(20.0), 1e-9) << "leg from " << start << " s";
    EXPECT_LT(turned * rudder, 0.0) << "leg from " << start << " s turns the wrong way";
    EXPECT_GT(std::abs(turned), common::deg_to_rad(90.0)) << "leg from " << start << " s";
  }
  // The depth loop holds each reference from 40 s after it is set, through the turns.
  double roll = 0.0, roll_rate = 0.0, sway = 0.0;
  for (const telemetry::Sample& s : t.samples) {
    roll = std::max(roll, std::abs(s.roll));
    roll_rate = std::max(roll_rate, std::abs(s.p));
    sway = std::max(sway, std::abs(s.v));
    const bool held =
        (s.t > 40 && s.t < 60) || (s.t > 100 && s.t < 150) || (s.t > 190 && s.t < 240) || s.t > 280;
    if (held) {
      ASSERT_LT(std::abs(s.z - s.depth_ref), 0.2) << "at t = " << s.t << " s";
    }
  }
  // Roll and sway large enough for the lateral terms to matter (p|p| of K_pp: 2.5e-3 rad^2/s^2).
  EXPECT_GT(roll, common::deg_to_rad(3.0));
  EXPECT_GT(roll_rate, 0.04);
  EXPECT_GT(sway, 0.3);
}

TEST(ShippedScenarios, DefaultDivesAndLevelsOff) {
  const telemetry::RunSummary r = telemetry::summarize(run("default"));
  EXPECT_GT(r.depth_change, 1.0);
  EXPECT_LT(r.min_pitch, common::deg_to_rad(-2.0));
  EXPECT_NEAR(r.final_pitch, 0.0, common::deg_to_rad(0.5));
  EXPECT_NEAR(r.late_depth_rate, 0.0, 0.002);
}

}  // namespace
}  // namespace divesim::sim
