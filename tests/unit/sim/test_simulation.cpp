// The simulation loop: exact tick arithmetic, when commands take effect, reset and determinism,
// the numerical guard, the flow seam.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

// A short scenario around INFANTE at trim (W = B, 8.85 N holds 0.5 m/s), with extra text appended.
scenario::Scenario trim_scenario(const std::string& extra = "", double duration_s = 10.0,
                                 const std::string& plant = "bullet") {
  const std::string text = "name = \"trim\"\nduration_s = " + common::format_number(duration_s) +
                           "\n[vehicle]\ngravity_m_s2 = 9.80\n"
                           "[physics]\nplant = \"" +
                           plant +
                           "\"\nstep_s = 0.005\ncontrol_rate_hz = 50\noutput_rate_hz = 10\n"
                           "[initial]\nposition_m = [0, 0, 20]\nvelocity_m_s = [0.5, 0, 0]\n"
                           "[[schedule]]\nt_s = 0\nthrust_N = 8.85\n" +
                           extra;
  return scenario::parse_scenario(text, "trim.toml", testing::assets_dir());
}

std::string csv(const telemetry::Telemetry& t) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(t, out);
  return out.str();
}

TEST(Simulation, TicksAndSampleTimesAreExactMultiplesOfTheStep) {
  Simulation sim(trim_scenario());
  EXPECT_EQ(sim.control_ticks(), 500);
  EXPECT_EQ(sim.run(), RunStatus::Finished);
  EXPECT_EQ(sim.control_tick(), 500);
  EXPECT_EQ(sim.time(), 2000 * 0.005);
  const auto& samples = sim.telemetry().samples;
  ASSERT_EQ(samples.size(), 101u);  // t = 0, 0.1, ..., 10
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(samples[k].t, static_cast<double>(20 * k) * 0.005) << k;  // tick * step, never a running sum
  }
  // Finished is final.
  EXPECT_EQ(sim.advance(), RunStatus::Finished);
  EXPECT_EQ(sim.control_tick(), 500);
  EXPECT_EQ(sim.telemetry().samples.size(), 101u);
}

TEST(Simulation, TelemetryNamesTheRunAndStartsWithTheThrustInForce) {
  Simulation sim(trim_scenario());
  EXPECT_EQ(sim.telemetry().scenario, "trim");
  EXPECT_EQ(sim.telemetry().controller, "open_loop");
  const telemetry::Sample& s0 = sim.current();
  EXPECT_EQ(s0.t, 0.0);
  EXPECT_EQ(s0.z, 20.0);
  EXPECT_EQ(s0.u, 0.5);
  EXPECT_EQ(s0.thrust_cmd, 8.85);
  EXPECT_EQ(s0.thrust, 8.85);
  EXPECT_TRUE(std::isnan(s0.depth_ref));  // open loop tracks no reference
}

TEST(Simulation, ScheduleEntriesActAtTheirControlTickAndCarryOver) {
  // 1.01 s is between control ticks (every 0.02 s): it takes effect at the next one, 1.02 s.
  Simulation sim(
      trim_scenario("[[schedule]]\nt_s = 1.0\nstern_deg = 20\n[[schedule]]\nt_s = 1.01\nrudder_deg = -5\n"));
  while (sim.time() < 0.979) sim.advance();  // t = 0.98
  EXPECT_EQ(sim.current().stern_cmd, 0.0);
  sim.advance();  // t = 1.0
  EXPECT_EQ(sim.current().stern_cmd, common::deg_to_rad(20.0));
  EXPECT_EQ(sim.current().rudder_cmd, 0.0);
  EXPECT_EQ(sim.current().thrust_cmd, 8.85);  // carried over from t = 0
  sim.advance();                              // t = 1.02
  EXPECT_EQ(sim.current().rudder_cmd, common::deg_to_rad(-5.0));
  EXPECT_EQ(sim.current().stern_cmd, common::deg_to_rad(20.0));
  // One second after the command the plane has slewed 10 degrees at the 10 deg/s rate limit.
  while (sim.time() < 1.999) sim.advance();
  EXPECT_NEAR(sim.current().stern, common::deg_to_rad(10.0), 1e-12);
  EXPECT_TRUE(sim.actuators().stern().rate_limited());
}

TEST(Simulation, ResetRepeatsTheRunBitForBit) {
  Simulation sim(trim_scenario("[[schedule]]\nt_s = 2\nstern_deg = 15\nrudder_deg = 10\n"));
  sim.run();
  const std::string first = csv(sim.telemetry());
  sim.reset();
  EXPECT_EQ(sim.telemetry().samples.size(), 1u);
  EXPECT_EQ(sim.control_tick(), 0);
  sim.run();
  EXPECT_EQ(csv(sim.telemetry()), first);
  // And a second Simulation of the same scenario.
  Simulation again(trim_scenario("[[schedule]]\nt_s = 2\nstern_deg = 15\nrudder_deg = 10\n"));
  again.run();
  EXPECT_EQ(csv(again.telemetry()), first);
}

// Commands NaN thrust from t = 5 s on, like a controller gone wrong.
class NanSource final : public CommandSource {
 public:
  std::string name() const override { return "nan_source"; }
  void reset() override {}
  Command update(const ControlInput& in) override {
    Command c;
    c.actuators.thrust = in.t >= 5.0 ? std::nan("") : 8.85;
    return c;
  }
};

TEST(Simulation, NonFiniteStateStopsTheRunAndKeepsTheTelemetrySoFar) {
  for (const std::string plant : {"bullet", "rk4"}) {
    Simulation sim(trim_scenario("", 10.0, plant), std::make_unique<NanSource>());
    EXPECT_EQ(sim.run(), RunStatus::Failed) << plant;
    const telemetry::Telemetry& t = sim.telemetry();
    EXPECT_FALSE(t.complete);
    EXPECT_EQ(t.stop_reason.rfind("non-finite state at t = 5.005 s (physics tick 1001): ", 0), 0u)
        << t.stop_reason;
    EXPECT_NE(t.stop_reason.find("; last finite eta = ["), std::string::npos) << t.stop_reason;
    ASSERT_FALSE(t.samples.empty());
    EXPECT_EQ(t.samples.back().t, 1000 * 0.005);  // the last recorded instant, its NaN command included
    EXPECT_TRUE(std::isnan(t.samples.back().thrust_cmd));
    EXPECT_TRUE(std::isfinite(t.samples.back().z));
    EXPECT_EQ(sim.advance(), RunStatus::Failed);  // stays stopped
    // The partial telemetry is still a valid file.
    EXPECT_NO_THROW(telemetry::parse_telemetry_csv(csv(t), "t.csv"));
  }
}

TEST(Simulation, FlowSourceDrivesTheHullThroughTheWater) {
  // No thrust, at rest, in a 0.3 m/s current flowing east: the hull is carried east.
  scenario::Scenario s = trim_scenario("", 60.0);
  s.schedule.clear();
  s.initial.state.nu.setZero();
  Simulation sim(s);
  model::Flow current;
  current.current_ned = model::Vec3(0.0, 0.3, 0.0);
  int calls = 0;
  sim.set_flow_source([&](double, const model::RigidState&) {
    ++calls;
    return current;
  });
  sim.reset();
  sim.run();
  EXPECT_EQ(calls, 12000);  // once per physics step
  EXPECT_GT(sim.state().eta[1], 5.0);
  // Without the current it stays where it is.
  Simulation still(s);
  still.run();
  EXPECT_NEAR(still.state().eta[1], 0.0, 1e-12);
  EXPECT_NEAR(still.state().eta[0], 0.0, 1e-12);
}

TEST(Simulation, ProgressIsReportedInOrderUpToTheEnd) {
  Simulation sim(trim_scenario());
  std::vector<std::int64_t> ticks;
  RunCallbacks callbacks;
  callbacks.progress = [&](const Progress& p) {
    EXPECT_EQ(p.control_ticks, 500);
    EXPECT_EQ(p.duration, 10.0);
    ticks.push_back(p.control_tick);
  };
  sim.run(callbacks);
  ASSERT_GE(ticks.size(), 50u);
  EXPECT_TRUE(std::is_sorted(ticks.begin(), ticks.end()));
  EXPECT_EQ(ticks.back(), 500);
}

TEST(Simulation, StopEndsTheRunBetweenControlTicksAndKeepsItsTelemetry) {
  Simulation sim(trim_scenario());
  int asked = 0;
  RunCallbacks callbacks;
  callbacks.stop = [&] { return ++asked == 120; };
  const RunStatus status = sim.run(callbacks);
  EXPECT_EQ(status, RunStatus::Running);
  EXPECT_EQ(sim.control_tick(), 120);
  EXPECT_EQ(asked, 120);
  ASSERT_FALSE(sim.telemetry().samples.empty());
  EXPECT_LE(sim.telemetry().samples.back().t, sim.time());
  // The stopped run goes on where it stopped, to the same end as one run in one go.
  EXPECT_EQ(sim.run(), RunStatus::Finished);
  Simulation whole(trim_scenario());
  whole.run();
  ASSERT_EQ(sim.telemetry().samples.size(), whole.telemetry().samples.size());
  EXPECT_EQ(sim.state().eta, whole.state().eta);
}

TEST(Simulation, BothPlantsHoldTrim) {
  for (const std::string plant : {"bullet", "rk4"}) {
    Simulation sim(trim_scenario("", 60.0, plant));
    sim.run();
    EXPECT_NEAR(sim.state().eta[2], 20.0, 1e-9) << plant;
    EXPECT_NEAR(sim.state().nu[0], 0.5, 1e-9) << plant;
    EXPECT_NEAR(sim.state().eta[0], 30.0, 1e-6) << plant;
  }
}

}  // namespace
}  // namespace divesim::sim
