// REMUS 100 as a vehicle users run: remus100.toml loads to the model's own values, the two MSS
// reference trajectories rerun through the Simulation as `divesim run` does (RK4 plant, 0.01 s)
// match tests/data/remus100 within the bounds below, the closed-loop REMUS scenarios reach their
// depth, the telemetry's propeller columns round-trip, and the family-specific keys fail clearly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "common/paths.hpp"
#include "model/remus100.hpp"
#include "scenario/scenario_file.hpp"
#include "scenario/vehicle_file.hpp"
#include "sim/simulation.hpp"
#include "sim/surroundings.hpp"
#include "telemetry/metrics.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

scenario::Scenario shipped(const std::string& name) {
  return scenario::load_scenario(testing::shipped_scenario(name));
}

telemetry::Telemetry run(const scenario::Scenario& s) {
  Simulation sim(s);
  EXPECT_EQ(sim.run(), RunStatus::Finished) << s.name << ": " << sim.telemetry().stop_reason;
  return sim.take_telemetry();
}

// A reference CSV: '#' comment lines, a header, numeric rows; columns by name.
struct Reference {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
};

Reference read_reference(const std::string& file) {
  std::ifstream in(common::data_path("tests/data/remus100/" + file));
  EXPECT_TRUE(in) << file;
  Reference r;
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (names.empty()) {
      names = cells;
      continue;
    }
    // strtod: the lag columns decay into subnormals (5.7e-322), which std::stod refuses.
    for (std::size_t i = 0; i < cells.size() && i < names.size(); ++i)
      r.columns[names[i]].push_back(std::strtod(cells[i].c_str(), nullptr));
    ++r.rows;
  }
  return r;
}

double wrap_deg(double a) {
  return std::remainder(a, 360.0);
}

struct Worst {
  double position = 0, attitude = 0, speed = 0;  // [m], [deg], [m/s]
};

// Worst differences over the rows both share (time matched to 1e-6 s). MSS's rudder turns the other
// way, but the trajectory is DiveSim's own: positions, angles and velocities compare directly. The
// DiveSim run may start deeper (z_offset) since MSS has no surface.
Worst compare(const telemetry::Telemetry& t, const Reference& ref, const std::string& roll,
              const std::string& pitch, const std::string& yaw, const std::string& u, const std::string& v,
              const std::string& w, double z_offset) {
  Worst worst;
  std::size_t matched = 0;
  std::size_t k = 0;
  for (const telemetry::Sample& s : t.samples) {
    while (k < ref.rows && ref.columns.at("t_s")[k] < s.t - 1e-6) ++k;
    if (k >= ref.rows || std::abs(ref.columns.at("t_s")[k] - s.t) > 1e-6) continue;
    ++matched;
    const auto c = [&](const std::string& n) { return ref.columns.at(n)[k]; };
    const double dx = s.x - c("x_m"), dy = s.y - c("y_m"), dz = s.z - z_offset - c("z_m");
    worst.position = std::max(worst.position, std::sqrt(dx * dx + dy * dy + dz * dz));
    for (const auto& [mine, theirs] : {std::pair{s.roll, c(roll)}, {s.pitch, c(pitch)}, {s.yaw, c(yaw)}})
      worst.attitude = std::max(worst.attitude, std::abs(wrap_deg(mine / kDeg - theirs)));
    for (const auto& [mine, theirs] : {std::pair{s.u, c(u)}, {s.v, c(v)}, {s.w, c(w)}})
      worst.speed = std::max(worst.speed, std::abs(mine - theirs));
  }
  EXPECT_GT(matched, ref.rows * 9 / 10) << "rows matched in time";
  return worst;
}

TEST(RemusVehicleFile, LoadsToTheModelsOwnValues) {
  const scenario::VehicleDescription d =
      scenario::load_vehicle_file(common::data_path("assets/vehicles/remus100.toml"));
  ASSERT_EQ(d.model, "component_buildup");
  ASSERT_TRUE(d.buildup);
  const model::ComponentBuildupParams& a = *d.buildup;
  const model::ComponentBuildupParams b = model::remus100_params();
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(y)); };
  EXPECT_TRUE(near(a.length, b.length) && near(a.diameter, b.diameter) &&
              near(a.spheroid_scale, b.spheroid_scale));
  EXPECT_TRUE(near(a.planform_fraction, b.planform_fraction) &&
              near(a.hull_drag_coefficient, b.hull_drag_coefficient));
  EXPECT_TRUE(near(a.oswald_efficiency, b.oswald_efficiency) && a.cross_flow_strips == b.cross_flow_strips);
  EXPECT_TRUE(a.r_G.isApprox(b.r_G) && a.r_B == b.r_B);
  EXPECT_TRUE(near(a.rho, b.rho) && near(a.rho_rigid_body, b.rho_rigid_body) &&
              near(a.rho_added_mass, b.rho_added_mass));
  EXPECT_TRUE(near(a.rho_cross_flow, b.rho_cross_flow) && near(a.kinematic_viscosity, b.kinematic_viscosity));
  EXPECT_TRUE(near(a.gravity, b.gravity) && near(a.delta_weight, b.delta_weight));
  EXPECT_TRUE(near(a.roll_added_inertia_ratio, b.roll_added_inertia_ratio) &&
              a.drop_pitch_yaw_munk == b.drop_pitch_yaw_munk);
  EXPECT_TRUE(near(a.surge_time_constant, b.surge_time_constant) &&
              near(a.sway_time_constant, b.sway_time_constant));
  EXPECT_TRUE(near(a.yaw_time_constant, b.yaw_time_constant) &&
              near(a.roll_damping_ratio, b.roll_damping_ratio));
  EXPECT_TRUE(near(a.pitch_damping_ratio, b.pitch_damping_ratio) &&
              near(a.surge_fade_rate, b.surge_fade_rate));
  EXPECT_EQ(a.surge_fade_speed_as_mss, b.surge_fade_speed_as_mss);
  const auto& pa = a.propeller;
  const auto& pb = b.propeller;
  EXPECT_TRUE(near(pa.diameter, pb.diameter) && near(pa.thrust_deduction, pb.thrust_deduction) &&
              near(pa.advance_speed_ratio, pb.advance_speed_ratio));
  EXPECT_TRUE(near(pa.kt0, pb.kt0) && near(pa.kq0, pb.kq0) && near(pa.kt_max, pb.kt_max) &&
              near(pa.kq_max, pb.kq_max));
  EXPECT_TRUE(near(pa.j_max, pb.j_max) && near(pa.roll_torque_factor, pb.roll_torque_factor) &&
              near(pa.max_rpm, pb.max_rpm));
  for (const auto& [fa, fb] : {std::pair{a.rudder, b.rudder}, {a.stern, b.stern}})
    EXPECT_TRUE(near(fa.area, fb.area) && near(fa.lift_slope, fb.lift_slope) && near(fa.x, fb.x));
  EXPECT_TRUE(near(a.max_fin_angle, b.max_fin_angle));
  // The stand-in carries the shared values: 31.9 kg, g, the fins' saturation.
  EXPECT_NEAR(d.params.mass, 31.9, 0.05);
  EXPECT_DOUBLE_EQ(d.params.gravity, a.gravity);
  EXPECT_DOUBLE_EQ(d.params.fins.stall_angle, a.max_fin_angle);
  // INFANTE keeps its family without a model key.
  EXPECT_EQ(scenario::load_vehicle_file(common::data_path("assets/vehicles/infante.toml")).model,
            "coefficients");
}

TEST(RemusValidationScenario, Ref2IdealActuatorsInCurrentMatchesMss) {
  // Same integrator and step as MSS, ideal actuators: only rounding and the 1e-5 m/s^2 level of
  // the current's rotation differ. Bounds: 0.05 m, 0.1 deg, 0.005 m/s.
  const scenario::Scenario s = shipped("remus_ref2_current");
  ASSERT_EQ(s.physics.plant, "rk4");
  ASSERT_EQ(s.physics.step, 0.01);
  const telemetry::Telemetry t = run(s);
  const Worst w = compare(t, read_reference("ref2_ideal_current_200s.csv"), "roll_deg", "pitch_deg",
                          "yaw_deg", "u_m_s", "v_m_s", "w_m_s", 0.0);
  RecordProperty("worst_position_m", common::format_number(w.position));
  RecordProperty("worst_attitude_deg", common::format_number(w.attitude));
  RecordProperty("worst_speed_m_s", common::format_number(w.speed));
  std::printf("ref2 scenario (rk4, 0.01 s): worst position %.3g m, attitude %.3g deg, speed %.3g m/s\n",
              w.position, w.attitude, w.speed);
  EXPECT_LT(w.position, 0.05);
  EXPECT_LT(w.attitude, 0.1);
  EXPECT_LT(w.speed, 0.005);
  EXPECT_TRUE(t.propeller);
}

TEST(RemusValidationScenario, Ref1OpenLoopWithLagsMatchesMss) {
  // DiveSim integrates the lags exactly, MSS by forward Euler at 0.02 s (0.37 m, 0.11 deg, 0.01 m/s
  // apart by themselves, tests/data/remus100/README.md), and at a different step. Bounds: 1 m,
  // 0.3 deg, 0.02 m/s. The run starts at 50 m; MSS's starts at 0 (no surface).
  const scenario::Scenario s = shipped("remus_ref1_openloop");
  ASSERT_EQ(s.physics.plant, "rk4");
  ASSERT_EQ(s.physics.step, 0.01);
  const telemetry::Telemetry t = run(s);
  const Worst w = compare(t, read_reference("ref1_openloop_from_rest_300s.csv"), "phi_deg", "theta_deg",
                          "psi_deg", "u_mps", "v_mps", "w_mps", s.initial.state.eta[2]);
  std::printf("ref1 scenario (rk4, 0.01 s): worst position %.3g m, attitude %.3g deg, speed %.3g m/s\n",
              w.position, w.attitude, w.speed);
  EXPECT_LT(w.position, 1.0);
  EXPECT_LT(w.attitude, 0.3);
  EXPECT_LT(w.speed, 0.02);
  // The applied rpm follows the 1 s lag from zero: 63 % after 1 s.
  ASSERT_GT(t.samples.size(), 11u);
  EXPECT_NEAR(t.samples[10].propeller_rpm, 1525.0 * (1.0 - std::exp(-1.0)), 1.0);
  EXPECT_DOUBLE_EQ(t.samples[10].propeller_rpm_cmd, 1525.0);
}

struct ClosedLoopBound {
  const char* scenario;
  double t90_max;        // [s]
  double overshoot_max;  // [% of the step]
  double steady_max;     // |steady-state error| over the last 30 s [m]
};

void print_metrics(const std::string& name, const telemetry::RunMetrics& m) {
  std::printf(
      "%s: t90 %.1f s, overshoot %.2f %%, settling(5%%) %.1f s, steady error %.3f m, final speed %.3f m/s\n",
      name.c_str(), m.depth->rise_time, m.depth->overshoot, m.depth->settling_time_5,
      m.depth->steady_state_error, m.final_speed);
}

// Bounds from the measured runs (README.md "Vehicles"), with about 20 % margin on t90 (a retuning
// that slows a loop noticeably should fail), overshoot bounds of 1 % where none was measured and
// about twice the measured value otherwise, and 5 cm of steady error except for pid, whose slow depth
// integral (K_iz) is still trimming 8 cm at the end of the 200 s run.
const ClosedLoopBound kBounds[] = {
    {"remus_fuzzy_mrac_10m", 75.0, 1.0, 0.05},    // measured t90 63.7 s, no overshoot, 0.000 m
    {"remus_backstepping_10m", 32.0, 3.0, 0.05},  // measured 26.2 s, 1.3 %, 0.000 m
    {"remus_mrac_10m", 75.0, 1.0, 0.05},          // measured 62.5 s, no overshoot, 0.000 m
    {"remus_pid_10m", 40.0, 3.0, 0.15},           // measured 34.0 s, 1.1 %, 0.079 m
};

class RemusClosedLoop : public ::testing::TestWithParam<ClosedLoopBound> {};

TEST_P(RemusClosedLoop, ReachesTenMetresDeeper) {
  const ClosedLoopBound& b = GetParam();
  const scenario::Scenario s = shipped(b.scenario);
  const telemetry::Telemetry t = run(s);
  const telemetry::RunMetrics m = telemetry::compute_metrics(t, s.actuators.limits.stern.angle_limit);
  ASSERT_TRUE(m.depth);
  print_metrics(b.scenario, m);
  EXPECT_TRUE(t.propeller);
  EXPECT_LE(m.depth->rise_time, b.t90_max);
  EXPECT_LE(m.depth->overshoot, b.overshoot_max);
  // At the end: near 15 m, and the rpm speed hold at 1.5 m/s.
  EXPECT_LT(std::abs(m.depth->steady_state_error), b.steady_max);
  EXPECT_NEAR(m.final_speed, 1.5, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Controllers, RemusClosedLoop, ::testing::ValuesIn(kBounds),
                         [](const auto& param_info) {
                           std::string n = param_info.param.scenario;
                           n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
                           return n;
                         });

TEST(RemusTelemetry, PropellerColumnsRoundTrip) {
  telemetry::Telemetry t;
  t.scenario = "x";
  t.controller = "open_loop";
  t.propeller = true;
  t.signal_names = {"a[-]"};
  telemetry::Sample s;
  s.propeller_rpm_cmd = 1300;
  s.propeller_rpm = 1234.5;
  s.thrust = 9.25;
  s.signals = {0.5};
  t.samples = {s};
  std::ostringstream out;
  telemetry::write_telemetry_csv(t, out);
  EXPECT_NE(out.str().find("speed_ref_m_s,propeller_cmd_rpm,propeller_rpm,a[-]"), std::string::npos)
      << out.str();
  const telemetry::Telemetry back = telemetry::parse_telemetry_csv(out.str(), "x.csv");
  EXPECT_TRUE(back.propeller);
  ASSERT_EQ(back.samples.size(), 1u);
  EXPECT_EQ(back.samples[0].propeller_rpm_cmd, 1300);
  EXPECT_EQ(back.samples[0].propeller_rpm, 1234.5);
  EXPECT_EQ(back.samples[0].thrust, 9.25);
  EXPECT_EQ(back.signal_names, std::vector<std::string>{"a[-]"});
  EXPECT_EQ(back.samples[0].signals, std::vector<double>{0.5});
  // Without a propeller the columns are not written (INFANTE's files are unchanged).
  t.propeller = false;
  std::ostringstream plain;
  telemetry::write_telemetry_csv(t, plain);
  EXPECT_EQ(plain.str().find("propeller"), std::string::npos);
  EXPECT_FALSE(telemetry::parse_telemetry_csv(plain.str(), "y.csv").propeller);
  // A signal cannot take a propeller column's name.
  t.signal_names = {"propeller_rpm"};
  std::ostringstream bad;
  EXPECT_THROW(telemetry::write_telemetry_csv(t, bad), std::invalid_argument);
}

std::string load_error(const std::string& text) {
  try {
    (void)scenario::parse_scenario(text, "x.toml", common::data_path("assets/scenarios"));
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kRemus =
    "[vehicle]\nfile = \"remus100\"\n[initial]\nposition_m = [0, 0, 10]\nvelocity_m_s = [1.5, 0, 0]\n";
constexpr const char* kInfante =
    "[vehicle]\nfile = \"vehicles/infante.toml\"\n[initial]\nposition_m = [0, 0, 10]\n";

TEST(RemusScenarioErrors, FamilySpecificKeysFailClearly) {
  EXPECT_NE(load_error(std::string(kRemus) + "[[schedule]]\nt_s = 0\nthrust_N = 10\n")
                .find("schedule propeller_rpm"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kInfante) + "[[schedule]]\nt_s = 0\npropeller_rpm = 1000\n")
                .find("no propeller in rpm"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kInfante) + "[actuators.propeller]\nmax_rpm = 1000\n")
                .find("actuators.propeller"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kRemus) + "[actuators.propeller]\nmax_rpm = 2000\n")
                .find("propeller.max_rpm = 1525"),
            std::string::npos);
  EXPECT_NE(
      load_error(std::string(kRemus) + "[actuators.stern]\nlimit_deg = 25\n").find("fins.max_angle_deg = 20"),
      std::string::npos);
  // [uncertainty] names the build-up parameters, not the coefficient table's.
  EXPECT_NE(
      load_error(std::string(kRemus) +
                 "[uncertainty]\n[[uncertainty.perturbation]]\nparameter = \"hydro.M_ds\"\npercent = 5\n")
          .find("unknown parameter 'hydro.M_ds'"),
      std::string::npos);
  EXPECT_NE(load_error(std::string(kRemus) + "[uncertainty]\nplant_linear_set = \"A\"\n").find("linear sets"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kRemus) + "[physics]\nplant = \"thesis_tf\"\n").find("thesis_tf"),
            std::string::npos);
  EXPECT_NE(
      load_error(std::string(kRemus).replace(std::string(kRemus).find("\n"), 1, "\nlinear_set = \"A\"\n"))
          .find("linear sets"),
      std::string::npos);
  EXPECT_NE(
      load_error(
          std::string(kRemus) +
          "[control]\ncontroller = \"pid\"\n[control.speed_hold]\nK_p = 100\n[reference]\nspeed_m_s = 1.5\n"
          "[[reference.depth]]\nt_s = 0\ndepth_m = 12\n")
          .find("K_p_rpm"),
      std::string::npos);
}

TEST(RemusScenarioFile, ResolvedCopyLoadsBack) {
  // `divesim run` writes scenario.toml to repeat the run: it must load for a propeller vehicle too.
  for (const char* name : {"remus_ref1_openloop", "remus_pid_10m"}) {
    const scenario::Scenario s = shipped(name);
    const std::string text = scenario::scenario_to_toml(s);
    EXPECT_EQ(text.find("actuators.thrust"), std::string::npos) << name;
    const scenario::Scenario back =
        scenario::parse_scenario(text, "resolved.toml", common::data_path("assets/scenarios"));
    EXPECT_EQ(back.actuators.limits.propeller.max_rpm, s.actuators.limits.propeller.max_rpm);
    EXPECT_EQ(back.actuators.limits.propeller.time_constant, s.actuators.limits.propeller.time_constant);
    EXPECT_EQ(back.actuators.initial_rpm, s.actuators.initial_rpm);
    EXPECT_EQ(back.schedule.size(), s.schedule.size());
    // The same file again, but for the first comment line, which names the source.
    const std::string again = scenario::scenario_to_toml(back);
    EXPECT_EQ(again.substr(again.find('\n')), text.substr(text.find('\n')));
  }
}

TEST(RemusVehicleFileErrors, UnknownKeysAndRangesReadLikeInfantes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "divesim_remus_vehicle";
  std::filesystem::create_directories(dir);
  std::ifstream in(common::data_path("assets/vehicles/remus100.toml"));
  std::stringstream text;
  text << in.rdbuf();
  const auto error_of = [&](const std::string& from, const std::string& to) {
    std::string t = text.str();
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    const auto path = dir / "v.toml";
    std::ofstream(path) << t;
    try {
      (void)scenario::load_vehicle_file(path);
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("diameter_m = 0.19", "diametre_m = 0.19").find("did you mean"), std::string::npos);
  EXPECT_NE(error_of("diameter_m = 0.19", "diameter_m = -0.19").find("hull.diameter_m"), std::string::npos);
  EXPECT_NE(error_of("latitude_deg = 63.446827", "latitude_deg = 63.4\ngravity_m_s2 = 9.81").find("not both"),
            std::string::npos);
  EXPECT_NE(error_of("r_G_m = [0.0, 0.0, 0.02]", "r_G_m = [0.0, 0.0, -0.02]").find("hull"),
            std::string::npos);
  EXPECT_NE(error_of("model = \"component_buildup\"", "model = \"component_build_up\"").find("vehicle.model"),
            std::string::npos);
  // [shape], how the vehicle is drawn, is checked like the rest.
  EXPECT_NE(error_of("tail_offset_m = 0.0368", "tail_offset_m = 0.6").find("shape.tail_offset_m"),
            std::string::npos);
  EXPECT_NE(error_of("tail_length_m = 0.541", "tail_length_m = 1.541").find("shape.tail_length_m"),
            std::string::npos);
  EXPECT_NE(error_of("fin_x_m = -0.719", "fin_x_m = -0.9").find("shape.fin_x_m"), std::string::npos);
  EXPECT_NE(error_of("tail_angle_deg = 25.0", "tail_angle_deg = 50.0").find("shape.tail_angle_deg"),
            std::string::npos);
  EXPECT_NE(
      error_of("colour_rgb = [0.95, 0.74, 0.06]", "colour_rgb = [1.5, 0.74, 0.06]").find("shape.colour_rgb"),
      std::string::npos);
  EXPECT_NE(error_of("profile = \"myring\"", "profile = \"myrin\"").find("shape.profile"), std::string::npos);
  // The coefficient-only entry point refuses a build-up file, naming the key.
  try {
    (void)scenario::load_vehicle(common::data_path("assets/vehicles/remus100.toml"));
    ADD_FAILURE() << "load_vehicle accepted a component_buildup file";
  } catch (const common::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[vehicle] model = \"component_buildup\""), std::string::npos)
        << e.what();
  }
}

// REMUS 100 holding 5 m at 1.5 m/s under PID, optionally in beam seas (the waves travel east, the
// vehicle heads north: it meets them at their own period) and with a model uncertainty.
std::string remus_hold(const std::string& extra) {
  return "name = \"remus_hold\"\nduration_s = 200\nseed = 3\n"
         "[vehicle]\nfile = \"remus100\"\n"
         "[physics]\nplant = \"bullet\"\nstep_s = 0.005\ncontrol_rate_hz = 50\noutput_rate_hz = 10\n"
         "[initial]\nposition_m = [0.0, 0.0, 5.0]\nvelocity_m_s = [1.5, 0.0, 0.0]\n"
         "[actuators.stern]\nlimit_deg = 20.0\nrate_deg_s = 30.0\nlag_s = 0.1\n"
         "[actuators.propeller]\nmax_rpm = 1525.0\ntime_constant_s = 0.5\n"
         "[control]\ncontroller = \"pid\"\n"
         "[control.params]\nprefilter_omega = 0.15\nschedule_theta_max = 0\ntheta_max_deg = 15.0\n"
         "[reference]\nspeed_m_s = 1.5\n[[reference.depth]]\nt_s = 0\ndepth_m = 5.0\n" +
         extra;
}

scenario::Scenario parse(const std::string& text) {
  return scenario::parse_scenario(text, "remus_hold.toml", common::data_path("assets/scenarios"));
}

// The depth's oscillation at angular frequency omega after t = 100 s: a least-squares fit of
// mean + drift t + a cos + b sin, its amplitude and mean depth, and the spacing of its upward crossings.
struct Swing {
  double amplitude = 0.0, mean_depth = 0.0, period = 0.0, residual = 0.0;
};
Swing depth_swing(const telemetry::Telemetry& t, double omega) {
  std::vector<const telemetry::Sample*> late;
  for (const auto& sample : t.samples)
    if (sample.t >= 100.0) late.push_back(&sample);
  Eigen::MatrixXd a(static_cast<Eigen::Index>(late.size()), 4);
  Eigen::VectorXd z(static_cast<Eigen::Index>(late.size()));
  for (std::size_t i = 0; i < late.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a.row(r) << 1.0, late[i]->t, std::cos(omega * late[i]->t), std::sin(omega * late[i]->t);
    z(r) = late[i]->z;
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(z);
  Swing out;
  out.amplitude = std::hypot(c(2), c(3));
  out.mean_depth = z.mean();
  out.residual = (a * c - z).cwiseAbs().maxCoeff();
  std::vector<double> crossings;
  for (std::size_t i = 1; i < late.size(); ++i) {
    const double p = late[i - 1]->z - c(0) - c(1) * late[i - 1]->t, q = late[i]->z - c(0) - c(1) * late[i]->t;
    if (p < 0.0 && q >= 0.0)
      crossings.push_back(late[i - 1]->t + (late[i]->t - late[i - 1]->t) * p / (p - q));
  }
  if (crossings.size() >= 2)
    out.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  return out;
}

// Waves act on a build-up vehicle through the relative velocity (the strip model's orbital motion)
// and the strip loads, as on INFANTE. In 8 s beam seas of 0.5 m amplitude a neutrally buoyant REMUS
// with its fins fixed heaves with the water, a e^{-k z} at its mean depth, within 2 % and at the
// wave period; held at 5 m by the PID the swing stays bounded (the loop, far slower than 8 s, cannot
// cancel it and amplifies it a little) at the same period; in calm water the depth holds.
TEST(RemusEnvironment, WavesGiveABoundedDepthOscillationAtTheWavePeriod) {
  const std::string waves =
      "[[environment.waves.regular]]\namplitude_m = 0.5\nperiod_s = 8.0\ndirection_deg = 90.0\n";
  const double omega = 2.0 * std::numbers::pi / 8.0;
  const double k = omega * omega / model::remus100_params().gravity;  // deep water
  std::string open_loop = remus_hold(waves);
  open_loop.replace(open_loop.find("[control]"), std::string::npos,
                    "[[schedule]]\nt_s = 0\npropeller_rpm = 902.0\nstern_deg = 0.0\n" + waves);
  const Swing drifting = depth_swing(run(parse(open_loop)), omega);
  EXPECT_NEAR(drifting.amplitude / (0.5 * std::exp(-k * drifting.mean_depth)), 1.0, 0.02);
  EXPECT_NEAR(drifting.period, 8.0, 0.1);
  EXPECT_LT(drifting.residual, 0.02) << "a clean sine at the wave period";

  const telemetry::Telemetry held = run(parse(remus_hold(waves)));
  const Swing swing = depth_swing(held, omega);
  const double water = 0.5 * std::exp(-k * swing.mean_depth);
  EXPECT_GT(swing.amplitude, 0.5 * water) << "the waves move the vehicle";
  EXPECT_LT(swing.amplitude, 1.5 * water) << "bounded: no resonance";
  EXPECT_NEAR(swing.mean_depth, 5.0, 0.1) << "around the depth held";
  EXPECT_NEAR(swing.period, 8.0, 0.2) << "at the wave period";
  EXPECT_LT(depth_swing(run(parse(remus_hold(""))), omega).amplitude, 0.002) << "calm water: the depth holds";
  EXPECT_NE(std::find(held.signal_names.begin(), held.signal_names.end(), "wave.heave_force[N]"),
            held.signal_names.end());
}

// [uncertainty] on a build-up vehicle perturbs the plant's named coefficient only, from the seed,
// while the controllers keep the nominal vehicle: the run differs from the nominal one, repeats
// itself bit for bit, and the scenario written beside the telemetry loads back to the same draw.
TEST(RemusEnvironment, UncertaintyPerturbsThePlantsNamedCoefficient) {
  const std::string uncertainty =
      "[uncertainty]\n[[uncertainty.perturbation]]\nparameter = \"stern.lift_slope\"\npercent = 30\n";
  const scenario::Scenario s =
      parse(remus_hold(uncertainty) + "[[reference.depth]]\nt_s = 20\ndepth_m = 8.0\n");
  const scenario::Scenario nominal = parse(remus_hold("[[reference.depth]]\nt_s = 20\ndepth_m = 8.0\n"));
  std::vector<world::AppliedPerturbation> applied;
  const auto plant = plant_buildup_parameters(s, &applied);
  ASSERT_TRUE(plant.has_value());
  ASSERT_EQ(applied.size(), 1U);
  EXPECT_EQ(applied[0].parameter, "stern.lift_slope");
  EXPECT_EQ(applied[0].nominal, 0.7);
  EXPECT_EQ(plant->stern.lift_slope, applied[0].perturbed);
  EXPECT_NE(plant->stern.lift_slope, 0.7);
  EXPECT_LE(std::abs(plant->stern.lift_slope / 0.7 - 1.0), 0.3);
  EXPECT_EQ(s.vehicle.buildup->stern.lift_slope, 0.7) << "the controllers' vehicle stays nominal";
  std::vector<world::AppliedPerturbation> recorded;
  (void)plant_parameters(s, &recorded);  // what a sweep records: the same draw
  ASSERT_EQ(recorded.size(), 1U);
  EXPECT_EQ(recorded[0].perturbed, applied[0].perturbed);

  const telemetry::Telemetry a = run(s), b = run(s), n = run(nominal);
  ASSERT_EQ(a.samples.size(), n.samples.size());
  double differs = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].z, b.samples[i].z) << "t = " << a.samples[i].t;
    differs = std::max(differs, std::abs(a.samples[i].stern - n.samples[i].stern));
  }
  EXPECT_GT(differs, 1e-4) << "another fin authority takes other stern angles";
}

}  // namespace
}  // namespace divesim::sim
