// The environment in the loop: the [environment], [sensors], [estimator] and [uncertainty] scenario
// sections (round trip and errors), and what they do to a run - the controller sees the sensors
// through the estimator, the speed hold works on the speed through the water, the plant is perturbed
// while the controller keeps the nominal model, each random stream is independent of the others,
// and the wave loads held between updates equal the loads evaluated every step at the same rate.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/simulation.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

// Closed loop at 0.5 m/s on the RK4 plant (50 Hz physics, 10 Hz control), a 2 m dive, plus `extra`.
std::string closed_loop(const std::string& extra, double duration_s = 120.0,
                        const std::string& controller = "pid") {
  return "name = \"loop\"\nduration_s = " + common::format_number(duration_s) +
         "\nseed = 11\n"
         "[vehicle]\ngravity_m_s2 = 9.80\n"
         "[physics]\nplant = \"rk4\"\nstep_s = 0.02\ncontrol_rate_hz = 10\noutput_rate_hz = 10\n"
         "[initial]\nposition_m = [0, 0, 8]\nvelocity_m_s = [0.5, 0, 0]\n"
         "[control]\ncontroller = \"" +
         controller +
         "\"\n"
         "[reference]\nspeed_m_s = 0.5\n[[reference.depth]]\nt_s = 0\ndepth_m = 10\n" +
         extra;
}

scenario::Scenario load(const std::string& text) {
  return scenario::parse_scenario(text, "loop.toml", testing::assets_dir());
}

std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const common::InputError& e) {
    std::string all;
    for (const auto& m : e.messages()) all += m + "\n";
    return all;
  }
  return "no error";
}

telemetry::Telemetry run(const scenario::Scenario& s) {
  Simulation sim(s);
  sim.run();
  return sim.take_telemetry();
}

std::string csv(const telemetry::Telemetry& t) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(t, out);
  return out.str();
}

std::size_t column(const telemetry::Telemetry& t, const std::string& name) {
  for (std::size_t i = 0; i < t.signal_names.size(); ++i)
    if (t.signal_names[i] == name) return i;
  ADD_FAILURE() << "no signal " << name;
  return 0;
}

const std::string kEverySection = R"(
[environment]
wave_update_rate_hz = 10
[environment.current.speed]
mean_m_s = 0.25
sigma_m_s = 0.05
correlation_time_s = 40
max_m_s = 0.6
[environment.current.direction]
mean_deg = 30
sigma_deg = 10
correlation_time_s = 300
[environment.current.vertical]
sigma_m_s = 0.01
[[environment.current.profile]]
depth_m = 0
speed_factor = 1
[[environment.current.profile]]
depth_m = 50
speed_factor = 0.5
direction_offset_deg = 20
[[environment.waves.regular]]
amplitude_m = 0.3
period_s = 9
direction_deg = 45
[environment.waves.irregular]
spectrum = "pierson_moskowitz"
significant_height_m = 0.8
peak_period_s = 6.5
components = 30
[environment.hull]
stations = 12
[sensors.depth]
sigma_m = 0.04
bias_m = 0.02
rate_hz = 5
[sensors.pitch]
sigma_deg = 0.2
[sensors.q]
sigma_deg_s = 0.05
bias_deg_s = 0.02
[sensors.accel_z]
sigma_m_s2 = 0.01
[estimator]
kind = "kalman"
[estimator.pitch]
pitch_sigma_deg = 0.2
[uncertainty]
plant_linear_set = "A"
[[uncertainty.perturbation]]
parameter = "hydro.M_uq"
percent = 40
[[uncertainty.perturbation]]
parameter = "r_B.z"
percent = 20
distribution = "normal"
clip_sigmas = 2
[[uncertainty.perturbation]]
parameter = "delta_weight"
amount = 22.4
)";

TEST(EnvLoopSections, EverySectionLoadsInSiUnitsAndWritesBackToItself) {
  const scenario::Scenario s = load(closed_loop(kEverySection));
  const auto& c = s.environment.params.current.value();
  EXPECT_DOUBLE_EQ(c.speed.mean, 0.25);
  EXPECT_DOUBLE_EQ(c.speed.mu, 1.0 / 40.0);
  EXPECT_DOUBLE_EQ(c.speed.upper, 0.6);
  EXPECT_DOUBLE_EQ(c.direction.mean, common::deg_to_rad(30));
  ASSERT_EQ(c.profile.size(), 2u);
  EXPECT_DOUBLE_EQ(c.profile[1].direction_offset, common::deg_to_rad(20));
  EXPECT_EQ(s.environment.physics_steps_per_wave_update, 5);  // 50 Hz physics / 10 Hz
  ASSERT_EQ(s.environment.params.waves.regular.size(), 1u);
  EXPECT_EQ(s.environment.params.waves.irregular->spectrum.kind, world::SpectrumKind::PiersonMoskowitz);
  EXPECT_EQ(s.environment.params.hull.stations, 12);
  const world::SensorParams& sensors = s.sensors.sensors.value();
  EXPECT_DOUBLE_EQ(sensors[world::Channel::Depth].bias, 0.02);
  EXPECT_DOUBLE_EQ(sensors[world::Channel::Pitch].sigma, common::deg_to_rad(0.2));
  EXPECT_DOUBLE_EQ(sensors[world::Channel::Q].bias, common::deg_to_rad(0.02));
  EXPECT_DOUBLE_EQ(sensors.gravity, s.vehicle.params.gravity);  // one g for plant and sensors
  EXPECT_EQ(s.sensors.estimator.kind, world::EstimatorKind::Kalman);
  EXPECT_EQ(s.uncertainty.plant_linear_set, std::optional<std::string>("A"));
  EXPECT_NE(s.uncertainty.plant_nominal.hydro.Z_uw, s.vehicle.params.hydro.Z_uw);  // Set A vs Set B
  ASSERT_EQ(s.uncertainty.spec.perturbations.size(), 3u);
  EXPECT_EQ(s.uncertainty.spec.perturbations[2].mode, world::PerturbationMode::Absolute);

  const std::string text = scenario::scenario_to_toml(s);
  scenario::Scenario again = scenario::parse_scenario(text, "loop.toml", testing::assets_dir());
  EXPECT_EQ(scenario::scenario_to_toml(again), text);
  // And it runs the same: every value survived the trip exactly.
  scenario::Scenario short_run = s, short_again = again;
  short_run.duration = short_again.duration = 20;
  short_run.control_ticks = short_again.control_ticks = 200;
  EXPECT_EQ(csv(run(short_run)), csv(run(short_again)));
}

TEST(EnvLoopSections, ErrorsNameTheKeyAndTheFix) {
  EXPECT_NE(
      error_of(closed_loop("[environment.current.speed]\nmean_ms = 0.3\n")).find("did you mean 'mean_m_s'"),
      std::string::npos);
  EXPECT_NE(error_of(closed_loop("[estimator]\nkind = \"kalman\"\n")).find("add a [sensors] section"),
            std::string::npos);
  EXPECT_NE(error_of(closed_loop("[estimator]\nkind = \"kalmann\"\n[sensors.depth]\nsigma_m = 0.1\n"))
                .find("did you mean 'kalman'"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          closed_loop("[[uncertainty.perturbation]]\nparameter = \"hydro.M_uw\"\npercent = 5\namount = 1\n"))
          .find("exactly one of percent (relative) and amount (absolute)"),
      std::string::npos);
  EXPECT_NE(error_of(closed_loop("[[uncertainty.perturbation]]\nparameter = \"hydro.M_wu\"\npercent = 5\n"))
                .find("did you mean 'hydro.M_uw'"),
            std::string::npos);
  const std::string pair_twice =
      error_of(closed_loop("[[uncertainty.perturbation]]\nparameter = \"hydro.N_vdot\"\npercent = 5\n"
                           "[[uncertainty.perturbation]]\nparameter = \"hydro.Y_rdot\"\npercent = 5\n"));
  EXPECT_NE(pair_twice.find(
                "\"hydro.Y_rdot\" is perturbed twice (hydro.Y_rdot and hydro.N_vdot are one parameter)"),
            std::string::npos)
      << pair_twice;
  EXPECT_NE(error_of(closed_loop("[[uncertainty.perturbation]]\nparameter = \"delta_weight\"\npercent = 5\n"))
                .find("delta_weight"),
            std::string::npos);  // relative to a nominal 0: would do nothing
  EXPECT_NE(error_of(closed_loop("[environment]\nwave_update_rate_hz = 7\n[[environment.waves.regular]]\n"
                                 "amplitude_m = 0.5\nperiod_s = 8\n"))
                .find("integer divisor of the physics rate"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          closed_loop(
              "[[environment.current.profile]]\ndepth_m = 10\n[[environment.current.profile]]\ndepth_m = 5\n"
              "[environment.current.speed]\nmean_m_s = 0.1\n"))
          .find("strictly increasing"),
      std::string::npos);
  const std::string positioned = error_of(closed_loop("[sensors.depth]\nsigma_m = -1\n"));
  EXPECT_NE(positioned.find("loop.toml:"), std::string::npos) << positioned;
  EXPECT_NE(positioned.find("sensors.depth.sigma_m"), std::string::npos) << positioned;
}

TEST(EnvLoop, WithoutTheSectionsARunIsWhatItWasWithoutThem) {
  const telemetry::Telemetry t = run(load(closed_loop("")));
  for (const auto& name : t.signal_names) EXPECT_EQ(name.find("measured."), std::string::npos) << name;
  // Still water, the true state and the nominal plant: the dive settles on the reference.
  EXPECT_NEAR(t.samples.back().z, 10.0, 0.3);
}

TEST(EnvLoop, TheControllerSeesTheSensorsThroughTheEstimator) {
  const std::string noise = "[sensors.depth]\nsigma_m = 0.1\nbias_m = 0.05\n";
  const auto error_stats = [](const telemetry::Telemetry& t) {
    const std::size_t k = column(t, "measured.z[m]");
    double sum = 0, squares = 0;
    std::size_t n = 0;
    for (const telemetry::Sample& s : t.samples) {
      if (s.t < 20) continue;  // past the estimator's start-up
      const double e = s.signals[k] - s.z;
      sum += e;
      squares += e * e;
      ++n;
    }
    const double mean = sum / static_cast<double>(n);
    return std::pair{mean, std::sqrt(squares / static_cast<double>(n) - mean * mean)};
  };
  const auto [raw_mean, raw_sigma] = error_stats(run(load(closed_loop(noise))));
  EXPECT_NEAR(raw_mean, 0.05, 0.02);   // the bias
  EXPECT_NEAR(raw_sigma, 0.1, 0.015);  // the noise, as read (raw estimator)
  const auto [kf_mean, kf_sigma] =
      error_stats(run(load(closed_loop(noise + "[estimator]\nkind = \"kalman\"\n"
                                               "[estimator.depth]\ndepth_sigma_m = 0.1\n"))));
  EXPECT_LT(kf_sigma, raw_sigma / 3);  // the filter the controller gets averages the noise out
  EXPECT_NEAR(kf_mean, 0.05, 0.03);    // but cannot know the bias
}

TEST(EnvLoop, TheSpeedHoldKeepsTheSpeedThroughTheWater) {
  // A 0.3 m/s current flowing the way the vehicle heads: through the water it must still do 0.5 m/s,
  // so over ground it does 0.8 m/s.
  const telemetry::Telemetry t =
      run(load(closed_loop("[environment.current.speed]\nmean_m_s = 0.3\n", 200.0)));
  EXPECT_NEAR(t.samples.back().u, 0.8, 0.02);
  EXPECT_NEAR(t.samples.back().speed_ref, 0.5, 1e-12);
}

TEST(EnvLoop, UncertaintyPerturbsThePlantNotTheController) {
  const scenario::Scenario s = load(closed_loop(kEverySection, 120.0, "backstepping"));
  Simulation sim(s);
  const model::VehicleParams& plant = sim.plant_parameters();
  // Set A's M_uq, perturbed within +-40 %; Set A's Z_uw untouched; W - B within +-22.4 N.
  const double set_a_m_uq = s.uncertainty.plant_nominal.hydro.M_uq;
  EXPECT_NE(plant.hydro.M_uq, set_a_m_uq);
  EXPECT_LE(std::abs(plant.hydro.M_uq / set_a_m_uq - 1.0), 0.4);
  EXPECT_EQ(plant.hydro.Z_uw, s.uncertainty.plant_nominal.hydro.Z_uw);
  EXPECT_LE(std::abs(plant.delta_weight), 22.4);
  EXPECT_NE(plant.delta_weight, 0.0);
  // The controller was built from the scenario's vehicle (Set B, nominal).
  EXPECT_EQ(sim.telemetry().gains.at("M_uq"), s.vehicle.params.hydro.M_uq);
  // Another seed, another plant.
  scenario::Scenario other = s;
  other.seed = 12;
  EXPECT_NE(Simulation(other).plant_parameters().hydro.M_uq, plant.hydro.M_uq);
}

TEST(EnvLoop, EachRandomStreamIsIndependentOfTheOthers) {
  const std::string waves = "[environment.waves.irregular]\nsignificant_height_m = 1\npeak_period_s = 7\n";
  const std::string uncertain = "[[uncertainty.perturbation]]\nparameter = \"hydro.M_uq\"\npercent = 40\n";
  const std::string sensors = "[sensors.depth]\nsigma_m = 0.1\n";
  const Simulation plain(load(closed_loop(waves + uncertain)));
  const Simulation with_sensors(load(closed_loop(waves + uncertain + sensors)));
  const Simulation without_waves(load(closed_loop(uncertain + sensors)));
  // Switching the sensors on changes neither the plant draw nor the sea.
  EXPECT_EQ(plain.plant_parameters().hydro.M_uq, with_sensors.plant_parameters().hydro.M_uq);
  EXPECT_EQ(plain.plant_parameters().hydro.M_uq, without_waves.plant_parameters().hydro.M_uq);
  for (double t : {0.0, 13.0, 77.7})
    EXPECT_EQ(plain.surroundings().environment()->surface_elevation(12.0, -3.0, t),
              with_sensors.surroundings().environment()->surface_elevation(12.0, -3.0, t));
}

// Wave loads evaluated at a lower rate and interpolated in between converge on the loads evaluated
// every physics step, and at the physics rate they are the same thing.
TEST(EnvLoop, WaveLoadsBetweenUpdatesConvergeOnLoadsEveryStep) {
  const std::string sea =
      "[environment.waves.irregular]\nsignificant_height_m = 1.25\npeak_period_s = 7.5\n"
      "components = 30\n";
  const auto at_rate = [&](const std::string& hz) {
    return run(load(closed_loop("[environment]\nwave_update_rate_hz = " + hz + "\n" + sea, 60.0)));
  };
  const telemetry::Telemetry every = at_rate("0");
  EXPECT_EQ(csv(at_rate("50")), csv(every));  // the physics rate, spelled two ways: the same bytes
  const telemetry::Telemetry calm = run(load(closed_loop("", 60.0)));
  const auto worst = [&](const telemetry::Telemetry& a, const telemetry::Telemetry& b) {
    double w = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i)
      w = std::max(w, std::abs(a.samples[i].z - b.samples[i].z));
    return w;
  };
  const double effect = worst(every, calm);  // what the waves do to the depth [m]
  const double at_5 = worst(at_rate("5"), every), at_10 = worst(at_rate("10"), every);
  EXPECT_GT(effect, 0.3) << "the sea must matter for this test to mean anything";
  EXPECT_LT(at_5, 0.05 * effect) << "5 Hz: " << at_5 << " m of a " << effect << " m wave effect";
  EXPECT_LT(at_10, 0.6 * at_5) << "the error must shrink with the rate";
  EXPECT_GT(at_5, 0.0);
}

TEST(EnvLoop, WavesHeaveANearSurfaceHullAndRunsRepeatExactly) {
  const std::string sea = "[environment.waves.irregular]\nsignificant_height_m = 1.25\npeak_period_s = 7.5\n";
  const scenario::Scenario s = load(closed_loop(sea, 60.0));
  const telemetry::Telemetry a = run(s);
  double w_max = 0;
  for (const telemetry::Sample& x : a.samples) w_max = std::max(w_max, std::abs(x.w));
  EXPECT_GT(w_max, 0.05) << "sea state 3 at 8 m moves the hull (still water: |w| stays below 0.02 m/s)";
  EXPECT_EQ(csv(run(s)), csv(a));
  // Reset runs it again from the start: the same current, waves and noise.
  Simulation sim(s);
  sim.run();
  sim.reset();
  sim.run();
  EXPECT_EQ(csv(sim.telemetry()), csv(a));
}

}  // namespace
}  // namespace divesim::sim
