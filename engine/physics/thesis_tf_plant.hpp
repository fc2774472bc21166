// The thesis' dive-plane plant exactly as printed (Rath 2014, eq. 3.6 / the line above it):
//   s theta(s) / delta_s(s) = (-197.84 s - 86.6653) / ((s + 0.4996)(s + 1.79664)),
// i.e. q/delta_s as a second-order transfer function and theta = integral of q, with the surge
// speed held at its initial value, no heave (w = 0), and depth from the kinematics
// dz/dt = -u sin(theta). docs/model.md §1.5 explains what is wrong with it: the fin gain was never
// divided by I_y - M_qdot (about 3392 times too large) and the restoring moment is missing. It is
// here only so the thesis' Figs. 3.3/3.4 can be reproduced beside the corrected 6-DOF model
// ([physics] plant = "thesis_tf"). Thrust, rudder and the water are ignored.
#pragma once

#include "physics/plant.hpp"

namespace divesim::physics {

class ThesisTfPlant final : public Plant {
 public:
  // Coefficients of q/delta_s = (b1 s + b0) / (s^2 + a1 s + a0) as printed.
  static constexpr double kB1 = -197.84, kB0 = -86.6653;
  static constexpr double kPole1 = 0.4996, kPole2 = 1.79664;

  std::string_view name() const override { return "thesis_tf"; }
  void reset(const model::RigidState& initial) override;
  // Throws std::invalid_argument for dt that is not positive and finite, PlantDiverged when the
  // tick would give a non-finite state.
  void step(const model::ActuatorState& act, const model::Flow& flow, double dt) override;
  model::RigidState state() const override;
  model::Vec6 last_acceleration() const override { return last_acceleration_; }

 private:
  // x = [x1, x2, theta, north, depth]: controllable canonical form of the q transfer function
  // (q = b0 x1 + b1 x2) plus the pitch integrator and the kinematics.
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  Vec5 derivative(const Vec5& x, double delta) const;

  Vec5 x_ = Vec5::Zero();
  double u_ = 0.0;  // held surge speed [m/s]
  model::Vec6 start_eta_ = model::Vec6::Zero();
  model::Vec6 last_acceleration_ = model::Vec6::Zero();
};

}  // namespace divesim::physics
