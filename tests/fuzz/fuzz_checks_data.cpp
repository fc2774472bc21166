// The checks of the data readers (vehicle file, telemetry CSV): the force models, but no plant or run loop.
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/input_error.hpp"
#include "fuzz/fuzz_checks.hpp"
#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "scenario/vehicle_file.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::fuzz {
namespace {

// One file per process, reused by every input (load_vehicle reads from a path).
const std::filesystem::path& vehicle_scratch() {
  static const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                            ("divesim-fuzz-vehicle-" + std::to_string(::getpid()) + ".toml");
  return path;
}

}  // namespace

void check_vehicle(std::string_view text) {
  check_vehicle_with(
      text, [](const std::filesystem::path& path) { return scenario::load_vehicle_file(path); },
      scenario::vehicle_to_toml);
}

namespace {

void write_scratch(std::string_view text) {
  std::ofstream out(vehicle_scratch(), std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw Finding{"cannot write the vehicle scratch file"};
}

// What VehicleModel promises a plant (model/vehicle_model.hpp), for either family.
void check_model(const model::VehicleModel& m, double max_rpm) {
  const model::Mat6& M = m.mass_matrix();
  if (!M.allFinite()) throw Finding{"an accepted vehicle has a non-finite mass matrix"};
  if (!M.isApprox(M.transpose(), 1e-9)) throw Finding{"an accepted vehicle's mass matrix is not symmetric"};
  const Eigen::SelfAdjointEigenSolver<model::Mat6> eig(0.5 * (M + M.transpose()));
  if (!(eig.eigenvalues().minCoeff() > 0))
    throw Finding{"an accepted vehicle's mass matrix is not positive definite"};
  if (!(std::isfinite(m.body_mass()) && m.body_mass() > 0 && m.body_inertia().allFinite() &&
        (m.body_inertia().array() > 0).all()))
    throw Finding{"an accepted vehicle's carrier body has a non-positive or non-finite mass or inertia"};
  // Rest; cruise; manoeuvring (pitched, rolled, turning, fins out) in a current; astern.
  struct Case {
    model::Vec6 eta, nu;
    model::ActuatorState act;
    model::Vec3 current;
  };
  Case cases[4];
  for (Case& c : cases) c = {model::Vec6::Zero(), model::Vec6::Zero(), {}, model::Vec3::Zero()};
  cases[1].nu << 1.5, 0, 0, 0, 0, 0;
  cases[1].act = {0.0, 0.0, 50.0, 0.5 * max_rpm};
  cases[2].eta << 10, -5, 20, 0.2, -0.3, 1.0;
  cases[2].nu << 2.0, 0.3, -0.2, 0.1, -0.05, 0.2;
  cases[2].act = {0.3, -0.2, 150.0, max_rpm};
  cases[2].current << 0.5, -0.3, 0.05;
  cases[3].nu << -0.5, 0, 0.1, 0, 0.02, 0;
  cases[3].act = {-0.1, 0.1, 0.0, -0.5 * max_rpm};
  for (const Case& c : cases) {
    model::Flow flow;
    flow.current_ned = c.current;
    if (!m.acceleration(c.eta, c.nu, c.act, flow).allFinite())
      throw Finding{"an accepted vehicle gives a non-finite acceleration"};
    if (!m.wrenches(c.eta, c.nu, c.act, flow).total().allFinite())
      throw Finding{"an accepted vehicle gives a non-finite wrench"};
  }
}

}  // namespace

void check_vehicle_with(std::string_view text, const LoadVehicle& load, const WriteVehicle& write) {
  write_scratch(text);
  scenario::VehicleDescription d;
  try {
    d = load(vehicle_scratch());
  } catch (const common::InputError&) {
    return;
  }
  if (d.buildup) {
    try {
      check_model(model::ComponentBuildup(*d.buildup), d.buildup->propeller.max_rpm);
    } catch (const std::invalid_argument& e) {
      throw Finding{std::string("an accepted component_buildup vehicle is refused by its model: ") +
                    e.what()};
    }
  } else {
    check_model(model::Hydrodynamics(d.params), 0.0);
  }
  // Written back and read from the same path, the description is the same, member by member.
  const std::string written = write(d);
  write_scratch(written);
  scenario::VehicleDescription again;
  try {
    again = load(vehicle_scratch());
  } catch (const common::InputError& e) {
    throw Finding{std::string("an accepted vehicle written back is refused: ") + e.what()};
  }
  if (const std::string diff = vehicle_difference(d, again); !diff.empty())
    throw Finding{"an accepted vehicle written back reads differently: " + diff};
}

std::string rewrite_telemetry(std::string_view text) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(telemetry::parse_telemetry_csv(text, "fuzz.csv"), out);
  return out.str();
}

void check_telemetry(std::string_view text) {
  check_telemetry_with(text, rewrite_telemetry);
}

void check_telemetry_with(std::string_view text, const RewriteTelemetry& rewrite) {
  // What was read can be written (the reader accepts nothing the writer cannot express) and reads
  // back to the same canonical text.
  std::string first;
  try {
    first = rewrite(text);
  } catch (const common::InputError&) {
    return;
  } catch (const std::invalid_argument&) {
    throw Finding{"accepted telemetry cannot be written back"};
  }
  std::string second;
  try {
    second = rewrite(first);
  } catch (const common::InputError&) {
    throw Finding{"rewritten telemetry is refused"};
  } catch (const std::invalid_argument&) {
    throw Finding{"rewritten telemetry cannot be written back"};
  }
  if (first != second) throw Finding{"telemetry changes in a write-read round trip"};
}

}  // namespace divesim::fuzz
