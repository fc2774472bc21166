#include "scenario/scenario_file.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "control/speed_hold.hpp"
#include "model/component_buildup.hpp"
#include "model/linearization.hpp"
#include "scenario/scenario_disturbance_sections.hpp"
#include "scenario/scenario_sections.hpp"
#include "scenario/toml_reader.hpp"

namespace divesim::scenario {
namespace {

constexpr double kMaxDuration = 1e6;  // [s], 11.6 days: far beyond any mission, catches unit slips

// Checks that need values from more than one section; run only on sections that parsed cleanly,
// so one mistake is not reported twice.
void check_across_sections(Scenario& s, TableReader root, TableReader initial, bool timing_ok,
                           bool initial_ok, const std::vector<TableReader>& schedule_readers) {
  const PhysicsConfig& p = s.physics;
  if (timing_ok) {
    const double samples = s.duration * p.output_rate;
    const double whole = std::round(samples);
    if (whole < 1 || std::abs(samples - whole) > 1e-9 * whole) {
      root.error("duration_s", "expected a whole number of output periods (1/output_rate_hz = " +
                                   common::format_number(1.0 / p.output_rate) + " s), got " +
                                   common::format_number(s.duration) + " s");
    } else {
      s.control_ticks = static_cast<std::int64_t>(whole) * p.control_ticks_per_output;
    }
    const double period = s.control_period();
    for (std::size_t i = 0; i < s.schedule.size() && i < schedule_readers.size(); ++i) {
      ScheduleEntry& e = s.schedule[i];
      if (e.t > s.duration) {
        TableReader(schedule_readers[i])
            .error("t_s", "expected a time within the run's duration_s = " +
                              common::format_number(s.duration) + " s, got " + common::format_number(e.t));
      }
      // A command takes effect at the first control tick at or after its time.
      e.control_tick = static_cast<std::int64_t>(std::ceil(e.t / period - 1e-9));
    }
  }
  if (initial_ok && p.seabed && p.plant == "bullet" && s.initial.state.eta[2] >= p.seabed_depth) {
    initial.error("position_m", "expected a start depth above the seabed (physics.seabed_depth_m = " +
                                    common::format_number(p.seabed_depth) + " m), got " +
                                    common::format_number(s.initial.state.eta[2]) + " m");
  }
}

// The keys that depend on the vehicle's model family: a propeller commanded in rpm for vehicles that
// have one, thrust in newtons for the others; what only the coefficient family supports.
void check_vehicle_family(Scenario& s, TableReader root, const std::vector<TableReader>& schedule_readers) {
  const VehicleConfig& v = s.vehicle;
  TableReader actuators = root.section("actuators");
  TableReader propeller = actuators.section("propeller");
  if (v.buildup) {
    // A fin limit the scenario does not write is the common 25 deg actuator, unless the vehicle's fins
    // saturate earlier: then the vehicle's saturation.
    for (const char* fin : {"stern", "rudder"}) {
      auto& f = std::string_view(fin) == "stern" ? s.actuators.limits.stern : s.actuators.limits.rudder;
      if (!actuators.section(fin).has("limit_deg"))
        f.angle_limit = std::min(f.angle_limit, v.buildup->max_fin_angle);
    }
  }
  if (v.has_propeller()) {
    const double vehicle_max = v.buildup->propeller.max_rpm;
    auto& limits = s.actuators.limits.propeller;
    if (limits.max_rpm == 0.0) {
      limits.max_rpm = vehicle_max;
    } else if (limits.max_rpm > vehicle_max * (1 + 1e-12)) {
      propeller.error(
          "max_rpm",
          "expected at most the vehicle's propeller.max_rpm = " + common::format_number(vehicle_max) +
              " rpm (" + v.file.filename().string() + "), got " + common::format_number(limits.max_rpm));
    }
    if (actuators.section("thrust").present()) {
      actuators.section("thrust").table_error(
          "table 'actuators.thrust': " + v.file.filename().string() +
          " has a propeller commanded in rpm; set [actuators.propeller] instead");
    }
    for (std::size_t i = 0; i < s.schedule.size() && i < schedule_readers.size(); ++i) {
      if (s.schedule[i].thrust)
        TableReader(schedule_readers[i])
            .error("thrust_N", "this vehicle's propeller is commanded in rpm (" + v.file.filename().string() +
                                   "); schedule propeller_rpm");
      if (s.schedule[i].speed)
        TableReader(schedule_readers[i])
            .error("speed_m_s",
                   "the open-loop speed hold sets a thrust, and this vehicle's "
                   "propeller is commanded in rpm (" +
                       v.file.filename().string() + "); schedule propeller_rpm");
    }
    if (s.physics.plant == "thesis_tf") {
      root.section("physics").error("plant", "plant \"thesis_tf\" is INFANTE's printed transfer function; " +
                                                 v.file.filename().string() + " needs \"bullet\" or \"rk4\"");
    }
  } else {
    if (propeller.present()) {
      propeller.table_error("table 'actuators.propeller': the vehicle (" + v.file.filename().string() +
                            ", model = \"" + v.model +
                            "\") has no propeller in rpm; its thrust is set in [actuators.thrust]");
    }
    for (std::size_t i = 0; i < s.schedule.size() && i < schedule_readers.size(); ++i) {
      if (s.schedule[i].propeller_rpm)
        TableReader(schedule_readers[i])
            .error("propeller_rpm", "the vehicle (" + v.file.filename().string() +
                                        ") has no propeller in rpm; schedule thrust_N");
    }
  }
  if (s.control) {
    // Each speed hold has its own parameters: thrust in newtons, or the propeller in rpm.
    const control::SpeedHold thrust_hold;
    const control::PropellerSpeedHold rpm_hold;
    const auto has = [](const auto& hold, const std::string& name) {
      for (const auto& info : hold.parameters())
        if (info.name == name) return true;
      return false;
    };
    TableReader speed = root.section("control").section("speed_hold");
    for (const auto& [name, value] : s.control->speed_hold) {
      if (v.has_propeller() && !has(rpm_hold, name))
        speed.error(
            name,
            "the vehicle's propeller is commanded in rpm (" + v.file.filename().string() +
                "); its speed hold takes K_p_rpm, K_i_rpm, integral_band, rpm_per_speed, rpm_min, rpm_max");
      if (!v.has_propeller() && !has(thrust_hold, name))
        speed.error(name,
                    "only for vehicles with a propeller commanded in rpm; the vehicle (" +
                        v.file.filename().string() +
                        ") has a thrust speed hold: K_p, K_i, integral_band, X_uu, thrust_min, thrust_max");
    }
  }
}

// The fastest pole of the build-up model's linearisation about straight and level flight at speed u
// (nu and the roll and pitch angles, by central differences) [1/s].
double fastest_buildup_pole(const model::ComponentBuildupParams& params, double u) {
  const model::ComponentBuildup m(params);
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  model::Vec6 eta = model::Vec6::Zero(), nu = model::Vec6::Zero();
  nu(0) = u;
  const model::ActuatorState act{};
  const model::Flow flow{};
  constexpr double h = 1e-6;
  for (int j = 0; j < 8; ++j) {
    model::Vec6 e1 = eta, e2 = eta, n1 = nu, n2 = nu;
    if (j < 6) {
      n1(j) += h, n2(j) -= h;
    } else {
      e1(j - 3) += h, e2(j - 3) -= h;  // phi, theta
    }
    A.block<6, 1>(0, j) = (m.acceleration(e1, n1, act, flow) - m.acceleration(e2, n2, act, flow)) / (2 * h);
  }
  A(6, 3) = 1.0;  // phi_dot = p
  A(7, 4) = 1.0;  // theta_dot = q
  return Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

// A step longer than this times the fastest time constant is refused: RK4 loses stability on a real
// pole at |lambda| dt = 2.79 and the Bullet plant's semi-implicit Euler at 2; 0.5 keeps either well
// inside its stable and accurate range.
constexpr double kMaxPoleStep = 0.5;

// Values each reader accepts on its own but that are physically meaningless together with the
// vehicle: fins beyond the stall angle (the lift model collapses there, so a controller commanding
// them is working against a made-up curve), and a physics step too coarse for the fastest dive-plane
// mode at the speeds of the run.
void check_physical_limits(const Scenario& s, TableReader physics, TableReader actuators) {
  const double stall = s.vehicle.params.fins.stall_angle;
  // component_buildup: the fins saturate at fins.max_angle_deg in the model (the stand-in's stall angle).
  const char* stall_key = s.vehicle.coefficients() ? "fins.stall_angle_deg" : "fins.max_angle_deg";
  const char* stall_why =
      s.vehicle.coefficients() ? " (lift collapses beyond it)" : " (the model saturates the fins there)";
  const std::pair<const char*, double> fins[] = {{"stern", s.actuators.limits.stern.angle_limit},
                                                 {"rudder", s.actuators.limits.rudder.angle_limit}};
  for (const auto& [fin, limit] : fins) {
    if (limit > stall * (1 + 1e-12)) {
      actuators.section(fin).error(
          "limit_deg", std::string("expected at most the vehicle's ") +
                           (s.vehicle.coefficients() ? "stall angle " : "fin saturation ") + stall_key +
                           " = " + common::format_number(common::rad_to_deg(stall)) + " deg" + stall_why +
                           ", got " + common::format_number(common::rad_to_deg(limit)) + " deg");
    }
  }
  double speed = std::abs(s.initial.state.nu[0]);
  if (s.reference.speed) speed = std::max(speed, std::abs(*s.reference.speed));
  double fastest = 0;  // [1/s]
  if (s.vehicle.coefficients()) {
    const model::Hydrodynamics hydro(s.vehicle.params);
    const auto lin = model::linearize_dive_plane(hydro, speed);
    fastest = lin.A.eigenvalues().cwiseAbs().maxCoeff();
  } else {
    fastest = fastest_buildup_pole(*s.vehicle.buildup, speed);
  }
  if (std::isfinite(fastest) && fastest * s.physics.step > kMaxPoleStep) {
    physics.error("step_s", "expected at most " + common::format_number(kMaxPoleStep / fastest) + " s (" +
                                common::format_number(kMaxPoleStep) + " / " + common::format_number(fastest) +
                                (s.vehicle.coefficients() ? " 1/s, the fastest dive-plane pole at u = "
                                                          : " 1/s, the fastest pole at u = ") +
                                common::format_number(speed) + " m/s), got " +
                                common::format_number(s.physics.step) + " s: too coarse to integrate");
  }
}

Scenario parse_document(TomlDocument& doc, const std::filesystem::path& source,
                        const std::filesystem::path& base_dir) {
  common::Diagnostics& diag = doc.diagnostics();
  TableReader root = doc.root();
  Scenario s;
  s.source = source;
  const std::size_t before_root = diag.count();
  s.name = root.string_or("name", source.stem().string());
  s.description = root.string_or("description", "");
  s.duration = root.number_or("duration_s", s.duration, Range::open_closed(0, kMaxDuration), "s");
  s.seed =
      static_cast<std::uint64_t>(root.integer_or("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  // Both end up on one line: in summaries, `divesim scenarios` and the telemetry's metadata.
  if (s.name.empty() || s.name.find_first_of("\n\r") != std::string::npos) {
    root.error("name", "expected a non-empty name on one line");
  }
  if (s.description.find_first_of("\n\r") != std::string::npos)
    root.error("description", "expected one line");
  const bool root_ok = diag.count() == before_root;

  s.vehicle = sections::parse_vehicle(root.section("vehicle"), base_dir, diag);

  const std::size_t before_physics = diag.count();
  s.physics = sections::parse_physics(root.section("physics"));
  const bool physics_ok = diag.count() == before_physics;

  const std::size_t before_initial = diag.count();
  TableReader initial = root.section("initial");
  s.initial = sections::parse_initial(initial);
  const bool initial_ok = diag.count() == before_initial;

  s.actuators = sections::parse_actuators(root.section("actuators"));

  const std::size_t before_schedule = diag.count();
  const std::vector<TableReader> schedule_readers = root.array_of_tables("schedule");
  s.schedule = sections::parse_schedule(schedule_readers);
  const bool schedule_ok = diag.count() == before_schedule;

  check_across_sections(s, root, initial, root_ok && physics_ok && schedule_ok, initial_ok && physics_ok,
                        schedule_readers);
  s.control = sections::parse_control(root.section("control"), base_dir);
  s.reference = sections::parse_reference(root.section("reference"));
  sections::check_closed_loop(s, root, schedule_readers, root_ok && physics_ok);
  s.environment = sections::parse_environment(root.section("environment"));
  if (!s.vehicle.file.empty()) check_vehicle_family(s, root, schedule_readers);
  s.sensors = sections::parse_sensors(root.section("sensors"), root.section("estimator"));
  s.uncertainty = sections::parse_uncertainty(root.section("uncertainty"), s.vehicle, diag);
  sections::check_disturbances(s, root, physics_ok);
  // Only on a vehicle and sections that loaded cleanly: the checks need their values.
  if (diag.empty()) {
    check_physical_limits(s, root.section("physics"), root.section("actuators"));
  }
  doc.finish();
  return s;
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& path) {
  TomlDocument doc = TomlDocument::parse_file(path);
  return parse_document(doc, path,
                        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

Scenario parse_scenario(std::string_view text, const std::string& display_name,
                        const std::filesystem::path& base_dir) {
  TomlDocument doc = TomlDocument::parse_string(text, display_name);
  return parse_document(doc, display_name, base_dir);
}

std::string scenario_to_toml(const Scenario& s) {
  TomlWriter out;
  out.comment("Resolved copy of " + s.source.string() + ", written by divesim: every default spelled out,");
  out.comment("the vehicle path made absolute. `divesim run` on this file repeats the run exactly.");
  out.string("name", s.name);
  out.string("description", s.description);
  out.number("duration_s", s.duration);
  out.integer("seed", static_cast<std::int64_t>(s.seed));
  sections::write_vehicle(s.vehicle, out);
  sections::write_physics(s.physics, out);
  sections::write_initial(s.initial, out);
  sections::write_actuators(s.actuators, out);
  sections::write_schedule(s.schedule, out);
  sections::write_control(s.control, out);
  sections::write_reference(s.reference, out);
  sections::write_environment(s.environment, out);
  sections::write_sensors(s.sensors, out);
  sections::write_uncertainty(s.uncertainty, out);
  return out.text();
}

}  // namespace divesim::scenario
