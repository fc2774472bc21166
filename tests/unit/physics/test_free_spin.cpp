// Torque-free spin of the bare rigid body (no water): the gyroscopic term omega x (I omega) lives in
// the model's C_RB(nu) nu and Bullet's own is switched off, so it is counted exactly once. Counted
// twice or not at all, the world-frame angular momentum L = R I omega is not conserved.
#include <gtest/gtest.h>

#include <cstdio>

#include "physics/bullet_plant.hpp"
#include "physics/rk4_plant.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"
#include "vacuum_body.hpp"

namespace divesim::physics::testing {
namespace {

const model::Vec3 kSpinInertia(700.0, 1700.0, 2000.0);

model::Vec3 angular_momentum(const model::RigidState& s) {
  return attitude_of(s) * kSpinInertia.cwiseProduct(s.nu.tail<3>());
}

double energy(const model::RigidState& s) {
  return 0.5 * s.nu.tail<3>().dot(kSpinInertia.cwiseProduct(s.nu.tail<3>()));
}

model::RigidState spinning() {
  model::RigidState s;
  s.eta(2) = 50.0;
  s.nu.tail<3>() = model::Vec3(0.5, 0.3, 0.1);  // tumbling about all three axes
  return s;
}

struct Drift {
  double momentum = 0;  // max |L(t) - L(0)| / |L(0)|
  double energy = 0;    // max |T(t) - T(0)| / T(0)
};

// Runs 60 s; extra_gyroscopic adds another -omega x (I omega) through the external wrench, i.e.
// what Bullet's own gyroscopic flag would do on top of the model.
Drift spin(Plant& plant, double dt, bool extra_gyroscopic) {
  plant.reset(spinning());
  const model::Vec3 l0 = angular_momentum(plant.state());
  const double t0 = energy(plant.state());
  Drift d;
  for (long k = 0; k < ticks_for(60.0, dt); ++k) {
    model::Flow flow;
    if (extra_gyroscopic) {
      const model::Vec3 w = plant.state().nu.tail<3>();
      flow.external_wrench.tail<3>() = -w.cross(kSpinInertia.cwiseProduct(w));
    }
    plant.step({}, flow, dt);
    d.momentum = std::max(d.momentum, (angular_momentum(plant.state()) - l0).norm() / l0.norm());
    d.energy = std::max(d.energy, std::abs(energy(plant.state()) - t0) / t0);
  }
  return d;
}

TEST(FreeSpin, Rk4ConservesMomentumAndEnergy) {
  Rk4Plant rk4(rigid_body_only());
  const Drift d = spin(rk4, 0.005, false);
  EXPECT_LT(d.momentum, 1e-8);
  EXPECT_LT(d.energy, 1e-8);
}

TEST(FreeSpin, BulletCountsTheGyroscopicTermOnce) {
  BulletPlant bullet(rigid_body_only(), PlantOptions{});
  const Drift once_coarse = spin(bullet, 0.005, false);
  const Drift once_fine = spin(bullet, 0.0025, false);
  const Drift twice = spin(bullet, 0.005, true);
  std::printf("free spin 60 s: |dL|/|L| = %.2e (dt 5 ms), %.2e (dt 2.5 ms), %.2e with the term twice\n",
              once_coarse.momentum, once_fine.momentum, twice.momentum);
  std::printf("                |dT|/T   = %.2e (dt 5 ms), %.2e (dt 2.5 ms), %.2e with the term twice\n",
              once_coarse.energy, once_fine.energy, twice.energy);
  // Counted once, the drift is the integrator's first-order error: small, and halving with dt.
  EXPECT_LT(once_coarse.momentum, 0.02);
  EXPECT_NEAR(once_coarse.momentum / once_fine.momentum, 2.0, 0.3);
  // Counted twice, the momentum vector swings away by an O(1) fraction.
  EXPECT_GT(twice.momentum, 0.3);
}

TEST(FreeSpin, BulletFollowsTheRk4Tumble) {
  BulletPlant bullet(rigid_body_only(), PlantOptions{});
  Rk4Plant rk4(rigid_body_only());
  const auto none = [](double) { return model::ActuatorState{}; };
  const TrajectoryError coarse =
      compare(run(bullet, spinning(), none, 0.005, 60.0, 0.5), run(rk4, spinning(), none, 0.005, 60.0, 0.5));
  const TrajectoryError fine =
      compare(run(bullet, spinning(), none, 0.0025, 60.0, 0.5), run(rk4, spinning(), none, 0.005, 60.0, 0.5));
  // 60 s of tumbling is about 36 rad of rotation; a first-order phase error of 0.3 % of it is 0.11 rad.
  EXPECT_LT(coarse.attitude, 0.2);
  EXPECT_NEAR(coarse.attitude / fine.attitude, 2.0, 0.3);
  EXPECT_NEAR(coarse.velocity / fine.velocity, 2.0, 0.3);
}

}  // namespace
}  // namespace divesim::physics::testing
