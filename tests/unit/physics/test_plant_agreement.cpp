// The Bullet path (semi-implicit Euler + compensated wrench) against the RK4 reference of the same
// equations over a long 3-D manoeuvre (design.md §4). Bullet is first order, so its error must
// halve with the step; the RK4 reference is fourth order and converged at the finest step.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics/bullet_plant.hpp"
#include "physics/rk4_plant.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

// Thrust 100 N, stern plane +10 deg for 100 s then -10 deg, rudder 10 deg throughout: a descending
// then climbing turn (about 35 m down and 85 m back up, pitch to -24/+25 deg, 2.6 turns at 1.34 m/s).
model::ActuatorState manoeuvre(double t) {
  // t = k dt; the margin keeps the switch on the same tick whatever the rounding of k dt.
  return {t < 100.0 - 1e-9 ? 10.0 * kDeg : -10.0 * kDeg, 10.0 * kDeg, 100.0};
}

model::RigidState start() {
  model::RigidState s;
  s.eta(2) = 100.0;  // deep enough to stay clear of the surface, far above the 200 m seabed
  s.nu(0) = 0.5;
  return s;
}

constexpr double kDuration = 300.0;
constexpr double kSample = 1.0;

Trajectory reference(double dt) {
  Rk4Plant rk4(divesim::testing::infante());
  return run(rk4, start(), manoeuvre, dt, kDuration, kSample);
}

Trajectory bullet(double dt) {
  BulletPlant plant(divesim::testing::infante(), PlantOptions{});
  Trajectory out = run(plant, start(), manoeuvre, dt, kDuration, kSample);
  EXPECT_EQ(plant.diagnostics().seabed_contact_points, 0);
  return out;
}

TEST(PlantAgreement, BulletConvergesToRk4AtFirstOrder) {
  const Trajectory ref = reference(0.0025);
  const double steps[] = {0.02, 0.01, 0.005};
  TrajectoryError err[3];
  std::printf("Bullet vs RK4 (dt = 0.0025 s), 300 s manoeuvre, max over 1 s samples:\n");
  std::printf("| dt [s] | position [m] | attitude [deg] | velocity [m/s, rad/s] | position ratio |\n");
  std::printf("|---|---|---|---|---|\n");
  for (int i = 0; i < 3; ++i) {
    err[i] = compare(bullet(steps[i]), ref);
    std::printf("| %.3f | %.4f | %.4f | %.2e | ", steps[i], err[i].position, err[i].attitude / kDeg,
                err[i].velocity);
    if (i == 0) {
      std::printf("- |\n");
    } else {
      std::printf("%.2f |\n", err[i - 1].position / err[i].position);
    }
  }
  for (int i = 1; i < 3; ++i) {
    // First order: halving dt halves each error (2 +- 0.3 leaves room for the O(dt^2) remainder).
    EXPECT_NEAR(err[i - 1].position / err[i].position, 2.0, 0.3) << "dt = " << steps[i];
    EXPECT_NEAR(err[i - 1].attitude / err[i].attitude, 2.0, 0.3) << "dt = " << steps[i];
    EXPECT_NEAR(err[i - 1].velocity / err[i].velocity, 2.0, 0.3) << "dt = " << steps[i];
  }
}

TEST(PlantAgreement, BulletAtSmallStepMatchesRk4) {
  // At dt = 1 ms the first-order error over the whole 300 s, 800 m manoeuvre stays below 2 cm and
  // 0.02 deg; the RK4 reference's own error is orders of magnitude smaller (next test).
  const TrajectoryError e = compare(bullet(0.001), reference(0.0025));
  std::printf("Bullet dt = 0.001 s vs RK4: position %.4f m, attitude %.5f deg, velocity %.2e\n", e.position,
              e.attitude / kDeg, e.velocity);
  EXPECT_LT(e.position, 0.02);
  EXPECT_LT(e.attitude, 0.02 * kDeg);
  EXPECT_LT(e.velocity, 2e-4);
}

TEST(PlantAgreement, Rk4ConvergesAtFourthOrder) {
  const Trajectory fine = reference(0.0025);
  const TrajectoryError coarse = compare(reference(0.04), fine);
  const TrajectoryError medium = compare(reference(0.02), fine);
  std::printf("RK4 vs RK4(0.0025 s): dt = 0.04 s %.3e m, dt = 0.02 s %.3e m\n", coarse.position,
              medium.position);
  // Halving the step divides the error by 2^4 = 16 for a smooth right-hand side; the cross-flow terms
  // w|w| and q|q| are only C1 where w or q crosses zero, which costs some of that (measured: ~11).
  // Anything above 8 is clearly beyond second order.
  EXPECT_GT(coarse.position / medium.position, 8.0);
  EXPECT_LT(coarse.position / medium.position, 20.0);
  // The 50 Hz reference of model.md §6 is accurate to well under a millimetre over the manoeuvre.
  EXPECT_LT(medium.position, 1e-3);
}

}  // namespace
}  // namespace divesim::physics::testing
