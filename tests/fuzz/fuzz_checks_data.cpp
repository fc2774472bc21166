// The checks of the readers in divesim_sim_data (vehicle file, telemetry CSV): no physics linked.
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/input_error.hpp"
#include "fuzz/fuzz_checks.hpp"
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
  check_vehicle_with(text, [](const std::filesystem::path& path) { return scenario::load_vehicle(path); });
}

void check_vehicle_with(std::string_view text, const LoadVehicle& load) {
  {
    std::ofstream out(vehicle_scratch(), std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) throw Finding{"cannot write the vehicle scratch file"};
  }
  model::VehicleParams p;
  try {
    p = load(vehicle_scratch());
  } catch (const common::InputError&) {
    return;
  }
  // load_vehicle promises a vehicle the model can integrate: finite, positive-definite mass matrix.
  const model::Hydrodynamics hydro(p);
  const model::Mat6 M = hydro.mass_matrix();
  if (!M.allFinite()) throw Finding{"an accepted vehicle has a non-finite mass matrix"};
  const Eigen::SelfAdjointEigenSolver<model::Mat6> eig(0.5 * (M + M.transpose()));
  if (!(eig.eigenvalues().minCoeff() > 0))
    throw Finding{"an accepted vehicle's mass matrix is not positive definite"};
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
