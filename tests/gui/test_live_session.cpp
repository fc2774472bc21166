// LiveSession: the run responds to live edits, only from the edit on, and the saved scenario replays the
// session exactly through the same loader and simulation `divesim run` uses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/input_error.hpp"
#include "common/paths.hpp"
#include "gui/live_session.hpp"
#include "gui/session_scene.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"

namespace divesim::gui {
namespace {

scenario::Scenario shipped(const char* name) {
  return scenario::load_scenario(common::data_path(std::string("assets/scenarios/") + name + ".toml"));
}

void run_until(LiveSession& s, double t) {
  while (s.time() < t - 1e-9 && s.running()) s.step();
}

const telemetry::Sample& sample_at(const telemetry::Telemetry& telemetry, double t) {
  for (const auto& s : telemetry.samples)
    if (std::abs(s.t - t) < 1e-9) return s;
  throw std::out_of_range("no sample at t = " + std::to_string(t));
}

TEST(LiveSession, DepthReferenceEditRecordedFromTheNextTickAndTheVehicleTurnsToIt) {
  // fuzzy_mrac_10m dives from 5 m to 15 m: nose down. Asking for 2 m at t = 20 s must turn the pitch
  // command nose up (theta > 0 in NED), and nothing before the edit may change.
  LiveSession edited(shipped("fuzzy_mrac_10m"));
  LiveSession untouched(shipped("fuzzy_mrac_10m"));
  run_until(edited, 20.0);
  run_until(untouched, 20.0);
  EXPECT_LT(edited.simulation().current().pitch_cmd, 0.0) << "diving towards 15 m pitches nose down";
  edited.set_depth_reference(2.0);
  EXPECT_DOUBLE_EQ(edited.depth_reference(), 2.0);
  run_until(edited, 60.0);
  run_until(untouched, 60.0);
  const auto& a = edited.simulation().telemetry();
  const auto& b = untouched.simulation().telemetry();
  EXPECT_EQ(sample_at(a, 20.0).depth_ref, 15.0);
  EXPECT_EQ(sample_at(a, 20.0).stern_cmd, sample_at(b, 20.0).stern_cmd) << "the past does not change";
  EXPECT_EQ(sample_at(a, 20.1).depth_ref, 2.0);
  EXPECT_EQ(sample_at(b, 20.1).depth_ref, 15.0);
  EXPECT_GT(sample_at(a, 60.0).pitch_cmd, 0.0) << "going up to 2 m pitches nose up";
  EXPECT_LT(sample_at(b, 60.0).pitch_cmd, 0.0);
  EXPECT_LT(sample_at(a, 60.0).z, sample_at(b, 60.0).z) << "shallower than the run that kept diving";
  EXPECT_FALSE(edited.tuned_live_at().has_value()) << "a reference step is a scenario point, not a live tune";
}

TEST(LiveSession, LiveGainChangeActsFromThenOnAndIsRemembered) {
  LiveSession tuned(shipped("fuzzy_mrac_10m"));
  LiveSession plain(shipped("fuzzy_mrac_10m"));
  run_until(tuned, 10.0);
  run_until(plain, 10.0);
  tuned.set_parameter("inner.gamma", 3.0);
  EXPECT_EQ(tuned.controller().get("inner.gamma"), 3.0);
  EXPECT_EQ(tuned.scenario().control->params.at("inner.gamma"), 3.0);
  ASSERT_TRUE(tuned.tuned_live_at().has_value());
  EXPECT_DOUBLE_EQ(*tuned.tuned_live_at(), 10.0);
  run_until(tuned, 40.0);
  run_until(plain, 40.0);
  const auto& a = tuned.simulation().telemetry().samples;
  const auto& b = plain.simulation().telemetry().samples;
  ASSERT_EQ(a.size(), b.size());
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i].stern_cmd - b[i].stern_cmd);
    (a[i].t <= 10.0 ? before : after) = std::max(a[i].t <= 10.0 ? before : after, d);
  }
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(after, 1e-4) << "a six times faster adaptation must move the stern plane differently";
}

TEST(LiveSession, RefusedParameterLeavesEverythingAsItWas) {
  LiveSession s(shipped("fuzzy_mrac_10m"));
  const auto params = s.scenario().control->params;
  EXPECT_THROW(s.set_parameter("inner.gamma", -1.0), std::invalid_argument);
  EXPECT_THROW(s.set_parameter("inner.no_such_gain", 1.0), std::invalid_argument);
  EXPECT_EQ(s.scenario().control->params, params);
  EXPECT_EQ(s.controller().get("inner.gamma"), 0.5);
  EXPECT_THROW(s.set_depth_reference(-3.0), std::invalid_argument);
  EXPECT_THROW(s.choose_controller("no_such_controller"), std::invalid_argument);
}

// The saved file, loaded and run by the ordinary loader and simulation, gives the session's samples
// bit for bit: edits at the start (a gain) and during the run (two depth steps) alike.
TEST(LiveSession, SavedScenarioReplaysTheSessionExactly) {
  LiveSession s(shipped("fuzzy_mrac_10m"));
  s.set_parameter("inner.gamma", 0.8);
  s.set_speed_reference(0.6);
  run_until(s, 7.3);
  s.set_depth_reference(9.0);
  run_until(s, 15.0);
  s.set_depth_reference(12.5);
  run_until(s, 25.0);
  ASSERT_FALSE(s.tuned_live_at().has_value());
  const auto file = std::filesystem::temp_directory_path() / "divesim_gui_saved_replay.toml";
  s.save_scenario(file);
  sim::Simulation replay(scenario::load_scenario(file));
  std::filesystem::remove(file);
  while (replay.control_tick() < s.simulation().control_tick()) replay.advance();
  const auto& a = s.simulation().telemetry();
  const auto& b = replay.telemetry();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.gains, b.gains);
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    SCOPED_TRACE("t = " + std::to_string(a.samples[i].t));
    EXPECT_EQ(a.samples[i].z, b.samples[i].z);
    EXPECT_EQ(a.samples[i].pitch, b.samples[i].pitch);
    EXPECT_EQ(a.samples[i].stern_cmd, b.samples[i].stern_cmd);
    EXPECT_EQ(a.samples[i].thrust_cmd, b.samples[i].thrust_cmd);
    EXPECT_EQ(a.samples[i].depth_ref, b.samples[i].depth_ref);
    EXPECT_EQ(a.samples[i].signals, b.samples[i].signals);
  }
  EXPECT_EQ(sample_at(a, 10.0).depth_ref, 9.0);
  EXPECT_EQ(sample_at(a, 20.0).depth_ref, 12.5);
  EXPECT_EQ(sample_at(a, 20.0).speed_ref, 0.6);
}

TEST(LiveSession, OpenLoopScenarioGetsTheDefaultControllerHoldingItsDepth) {
  LiveSession s(shipped("neutral_hold"));
  ASSERT_TRUE(s.scenario().control.has_value());
  EXPECT_EQ(s.scenario().control->controller, kDefaultController);
  EXPECT_EQ(s.depth_reference(), s.scenario().initial.state.eta[2]);
  for (const auto& e : s.scenario().schedule) {
    EXPECT_FALSE(e.stern.has_value());
    EXPECT_FALSE(e.thrust.has_value());
  }
}

TEST(LiveSession, ChoosingAControllerRestartsWithItsDefaults) {
  LiveSession s(shipped("fuzzy_mrac_10m"));
  run_until(s, 2.0);
  s.choose_controller("pid");
  EXPECT_EQ(s.controller().name(), "pid");
  EXPECT_TRUE(s.at_start());
  EXPECT_TRUE(s.scenario().control->params.empty());
  EXPECT_EQ(s.depth_reference(), 15.0) << "the reference stays";
}

}  // namespace
}  // namespace divesim::gui

namespace divesim::gui {
namespace {

// The value of one telemetry field at t after running a fresh start of the session there.
double stern_cmd_at(LiveSession& s, double t) {
  run_until(s, t);
  return sample_at(s.simulation().telemetry(), t).stern_cmd;
}

TEST(LiveSession, DisturbanceSwitchesRestartWithoutThemAndBackExactly) {
  // Head seas and noisy sensors each move the stern-plane command; switched off, the run is the
  // still-water / perfect-sensor run from t = 0; switched back on, the very run it was (same seed).
  struct Case {
    const char* scenario;
    bool environment;  // else sensors
  };
  for (const Case c : {Case{"waves_depth_hold", true}, Case{"noisy_sensors_kalman", false}}) {
    SCOPED_TRACE(c.scenario);
    LiveSession s(shipped(c.scenario));
    ASSERT_TRUE(c.environment ? s.has_environment() : s.has_sensors());
    const double with = stern_cmd_at(s, 20.0);
    if (c.environment)
      s.set_environment(false);
    else
      s.set_sensors(false);
    EXPECT_EQ(s.time(), 0.0) << "switching restarts the run";
    EXPECT_FALSE(c.environment ? s.environment_on() : s.sensors_on());
    EXPECT_TRUE(c.environment ? s.has_environment() : s.has_sensors()) << "the switch stays offered";
    const std::string toml = s.scenario_toml();
    EXPECT_EQ(toml.find(c.environment ? "[environment.waves" : "[sensors."), std::string::npos) << toml;
    const double without = stern_cmd_at(s, 20.0);
    EXPECT_NE(without, with);
    if (c.environment)
      s.set_environment(true);
    else
      s.set_sensors(true);
    EXPECT_EQ(stern_cmd_at(s, 20.0), with);
  }
}

}  // namespace
}  // namespace divesim::gui

namespace divesim::gui {
namespace {

TEST(SessionScene, TheViewDrawsThePhysicsWavesAndCalmsWithTheEnvironmentOff) {
  LiveSession s(shipped("waves_depth_hold"));
  const render::SceneOptions waves = scene_options_for(s);
  const auto& components = s.simulation().surroundings().environment()->waves().components();
  ASSERT_EQ(waves.waves.size(), components.size());
  ASSERT_FALSE(components.empty());
  EXPECT_EQ(waves.waves[7].amplitude, components[7].amplitude);
  EXPECT_EQ(waves.waves[7].phase, components[7].phase);
  EXPECT_EQ(waves.seabed_depth_m, 200.0);
  s.reset();
  EXPECT_TRUE(same_surroundings(scene_options_for(s), waves)) << "a reset keeps the sea: no new scene";
  s.set_environment(false);
  const render::SceneOptions calm = scene_options_for(s);
  EXPECT_TRUE(calm.waves.empty());
  EXPECT_FALSE(same_surroundings(calm, waves));
  EXPECT_TRUE(scene_options_for(LiveSession(shipped("fuzzy_mrac_10m"))).waves.empty());
}

// The GUI draws the 3D view of the session's own vehicle: REMUS 100's torpedo from its file's [shape],
// INFANTE's model (no shape) otherwise; a new vehicle is a new scene.
TEST(SessionScene, TheViewDrawsTheSessionsVehicle) {
  const render::SceneOptions remus = scene_options_for(LiveSession(shipped("remus_pid_10m")));
  ASSERT_TRUE(remus.vehicle_shape.has_value());
  EXPECT_EQ(remus.vehicle_shape->length, 1.6);
  EXPECT_EQ(remus.vehicle_shape->diameter, 0.19);
  const render::SceneOptions infante = scene_options_for(LiveSession(shipped("fuzzy_mrac_10m")));
  EXPECT_FALSE(infante.vehicle_shape.has_value());
  EXPECT_FALSE(same_surroundings(remus, infante));
}

// The panel's speed hold is the one the run uses: the rpm PI for a propeller vehicle (with the
// model's feed-forward and the propeller's limit), the thrust PI otherwise; its parameters are the
// telemetry's speed_hold.* gains and its signals the last sample's speed_hold.* signals.
TEST(LiveSession, TheSpeedHoldShownIsTheRunsRpmOrThrustHold) {
  for (const char* name : {"remus_pid_10m", "fuzzy_mrac_10m"}) {
    LiveSession s(shipped(name));
    run_until(s, 5.0);
    const sim::SpeedHoldView hold = s.speed_hold();
    const bool remus = std::string(name) == "remus_pid_10m";
    EXPECT_EQ(hold.rpm, remus) << name;
    const auto& telemetry = s.simulation().telemetry();
    ASSERT_EQ(hold.parameters.size(), hold.values.size());
    std::size_t from_the_run = 0;
    for (std::size_t i = 0; i < hold.parameters.size(); ++i) {
      const auto gain = telemetry.gains.find("speed_hold." + hold.parameters[i].name);
      ASSERT_NE(gain, telemetry.gains.end()) << name << ": " << hold.parameters[i].name;
      EXPECT_EQ(gain->second, hold.values[i]) << name << ": " << hold.parameters[i].name;
      ++from_the_run;
    }
    EXPECT_GE(from_the_run, 5U);
    const auto value = [&](const std::string& parameter) {
      for (std::size_t i = 0; i < hold.parameters.size(); ++i)
        if (hold.parameters[i].name == parameter) return hold.values[i];
      ADD_FAILURE() << name << ": no parameter " << parameter;
      return 0.0;
    };
    if (remus) {
      EXPECT_NEAR(value("rpm_per_speed"), 601.0, 1.0) << "902 rpm hold 1.5 m/s (docs/vehicle-format.md)";
      EXPECT_EQ(value("rpm_max"), 1525.0);
      EXPECT_EQ(value("K_p_rpm"), 300.0);
    } else {
      EXPECT_EQ(value("X_uu"), s.scenario().vehicle.params.hydro.X_uu);
    }
    // The signals: the telemetry's speed_hold.* columns of the last sample, in order.
    const auto& last = telemetry.samples.back();
    std::size_t matched = 0;
    for (std::size_t k = 0; k < telemetry.signal_names.size(); ++k) {
      if (telemetry.signal_names[k].rfind("speed_hold.", 0) != 0) continue;
      ASSERT_LT(matched, hold.signals.size()) << name;
      EXPECT_EQ(telemetry.signal_names[k],
                "speed_hold." + hold.signals[matched].name + "[" + hold.signals[matched].unit + "]");
      EXPECT_EQ(last.signals[k], hold.signal_values[matched]) << telemetry.signal_names[k];
      ++matched;
    }
    EXPECT_EQ(matched, hold.signals.size()) << name;
    EXPECT_GT(matched, 0U) << name;
  }
}

}  // namespace
}  // namespace divesim::gui
