// The simulation stops deliberately, with the time, the state and the reason, instead of
// integrating nonsense: divergence beyond physical bounds, surfacing, and sinking through the floor
// of a plant without contacts. The Bullet plant's seabed holds the hull. Telemetry up to the stop
// is kept and marked incomplete.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/number_format.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim {
namespace {

using sim::RunStatus;

// INFANTE at 0.5 m/s and start depth z0, W - B = delta_weight_N (negative: light), open loop.
scenario::Scenario scenario(double z0, double delta_weight, const std::string& plant,
                            const std::string& physics_extra = "", double duration_s = 60.0) {
  const std::string text =
      "name = \"guard\"\nduration_s = " + common::format_number(duration_s) +
      "\n[vehicle]\ngravity_m_s2 = 9.80\ndelta_weight_N = " + common::format_number(delta_weight) +
      "\n[physics]\nplant = \"" + plant + "\"\nstep_s = 0.005\ncontrol_rate_hz = 50\noutput_rate_hz = 10\n" +
      physics_extra + "[initial]\nposition_m = [0, 0, " + common::format_number(z0) +
      "]\nvelocity_m_s = [0.5, 0, 0]\n[[schedule]]\nt_s = 0\nthrust_N = 8.85\n";
  return scenario::parse_scenario(text, "guard.toml", testing::assets_dir());
}

void expect_stopped(sim::Simulation& sim, const std::string& reason_start) {
  EXPECT_EQ(sim.run(), RunStatus::Failed);
  const telemetry::Telemetry& t = sim.telemetry();
  EXPECT_FALSE(t.complete);
  EXPECT_EQ(t.stop_reason.rfind(reason_start, 0), 0u) << t.stop_reason;
  EXPECT_NE(t.stop_reason.find(" at t = "), std::string::npos) << t.stop_reason;
  EXPECT_NE(t.stop_reason.find("eta = ["), std::string::npos) << t.stop_reason;
  ASSERT_GE(t.samples.size(), 2u);  // what came before the stop is kept
  for (const auto& s : t.samples) EXPECT_TRUE(std::isfinite(s.z) && std::isfinite(s.w));
  EXPECT_LT(sim.time(), sim.scenario().duration);
  EXPECT_EQ(sim.advance(), RunStatus::Failed);  // and it stays stopped
}

TEST(NumericalGuards, ALightVehicleStopsWhereItSurfaces) {
  for (const std::string plant : {"bullet", "rk4"}) {
    SCOPED_TRACE(plant);
    sim::Simulation sim(scenario(1.0, -3000.0, plant));
    expect_stopped(sim, "surfaced: the centre of gravity rose above the water surface");
    EXPECT_LT(sim.state().eta[2], 0.5);  // it did rise most of the metre before the stop
    EXPECT_GE(sim.state().eta[2], 0.0);  // the kept state is the last one in the water
  }
}

TEST(NumericalGuards, AHeavyVehicleOnAPlantWithoutContactsStopsAtTheSeabed) {
  sim::Simulation sim(scenario(10.0, 3000.0, "rk4", "seabed_depth_m = 12\n"));
  expect_stopped(sim, "grounded: reached the seabed at z = ");
  EXPECT_LE(sim.state().eta[2], 12.0);
  EXPECT_GT(sim.state().eta[2], 11.0);
}

TEST(NumericalGuards, TheBulletSeabedHoldsAHeavyVehicleForTheWholeRun) {
  sim::Simulation sim(scenario(10.0, 3000.0, "bullet", "seabed_depth_m = 12\n", 120.0));
  EXPECT_EQ(sim.run(), RunStatus::Finished) << sim.telemetry().stop_reason;
  const auto& samples = sim.telemetry().samples;
  // It reached the bottom and rests on it: not through it, not bouncing off it.
  EXPECT_GT(samples.back().z, 11.0);
  for (const auto& s : samples) {
    ASSERT_TRUE(std::isfinite(s.z));
    EXPECT_LT(s.z, 12.0) << "t = " << s.t;
  }
  EXPECT_LT(std::abs(samples.back().w), 0.01);
}

TEST(NumericalGuards, AWaterJetFasterThanAnyVehicleIsStoppedAsDivergence) {
  sim::Simulation sim(scenario(50.0, 0.0, "rk4"));
  // A 40 m/s current is not physical: within seconds it drags the hull past the 30 m/s bound.
  sim.set_flow_source([](double, const model::RigidState&) {
    model::Flow f;
    f.current_ned = model::Vec3(40.0, 0.0, 0.0);
    return f;
  });
  sim.reset();
  expect_stopped(sim, "diverged: speed |(u, v, w)| = ");
  EXPECT_NE(sim.telemetry().stop_reason.find("likely cause"), std::string::npos);
}

}  // namespace
}  // namespace divesim
