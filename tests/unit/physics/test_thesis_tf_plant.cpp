// The thesis' printed dive-plane transfer function as a plant ("thesis_tf"): its pitch-rate step
// response is the thesis' own eq. 3.7, and it is 3392 times more responsive than the corrected
// model of docs/model.md §1.5.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/plant_factory.hpp"
#include "physics/thesis_tf_plant.hpp"

namespace divesim::physics {
namespace {

TEST(ThesisTfPlant, PitchRateStepResponseIsTheThesisEquation37) {
  // Eq. 3.7 (a unit step of delta_s, as the thesis writes it): -18.775 e^{-0.4996 t} +
  // 115.33 e^{-1.79664 t} - 96.554, which is the step response of q = s theta.
  ThesisTfPlant plant;
  model::RigidState start;
  start.nu[0] = 0.5;
  start.eta[2] = 20.0;
  plant.reset(start);
  model::ActuatorState act;
  act.stern = 1.0;
  const double dt = 0.001;
  for (int k = 1; k <= 10000; ++k) {
    plant.step(act, {}, dt);
    if (k % 500 == 0) {
      const double t = k * dt;
      const double expected = -18.775 * std::exp(-0.4996 * t) + 115.33 * std::exp(-1.79664 * t) - 96.554;
      EXPECT_NEAR(plant.state().nu[4], expected, 0.02) << t;  // the thesis rounds to 5 digits
    }
  }
  // Nose down for a positive stern plane, surge speed held, depth from the kinematics.
  const model::RigidState s = plant.state();
  EXPECT_LT(s.eta[4], 0.0);
  EXPECT_EQ(s.nu[0], 0.5);
  // q_dot at t = 10 s, from the derivative of eq. 3.7 (the slow pole has not died out yet).
  const double q_dot =
      18.775 * 0.4996 * std::exp(-0.4996 * 10.0) - 115.33 * 1.79664 * std::exp(-1.79664 * 10.0);
  EXPECT_NEAR(plant.last_acceleration()[4], q_dot, 1e-3);
}

TEST(ThesisTfPlant, IsSelectableByNameAndDivesWithKinematics) {
  auto plant = make_plant("thesis_tf", model::VehicleParams{});
  EXPECT_EQ(plant->name(), "thesis_tf");
  model::RigidState start;
  start.nu[0] = 0.5;
  plant->reset(start);
  model::ActuatorState act;
  act.stern = 0.001;  // a milliradian is plenty for this plant
  double z_prev = 0.0;
  for (int k = 0; k < 200; ++k) {
    plant->step(act, {}, 0.01);
    const model::RigidState s = plant->state();
    EXPECT_NEAR(s.eta[2] - z_prev, -0.5 * std::sin(s.eta[4]) * 0.01, 1e-4);  // dz/dt = -u sin(theta)
    z_prev = s.eta[2];
  }
  EXPECT_GT(z_prev, 0.0);
  EXPECT_THROW(plant->step(act, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::physics
