// The reference plant: classic fourth-order Runge-Kutta of the same equations the force module uses,
//   position_dot = R(q) nu_1,  q_dot = 1/2 q (x) [0, nu_2],  nu_dot = VehicleModel::acceleration,
// with the actuators and the water held over the tick. Attitude is a unit quaternion (body -> NED),
// renormalised after each tick, so there is no theta = ±90 deg singularity; the Euler angles of
// state() are extracted from it. Free water only: no seabed or any other contact.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "model/hydrodynamics.hpp"
#include "model/vehicle_model.hpp"
#include "model/vehicle_params.hpp"
#include "physics/plant.hpp"

namespace divesim::physics {

class Rk4Plant final : public Plant {
 public:
  // The coefficient-table model (model::Hydrodynamics) of these parameters.
  explicit Rk4Plant(const model::VehicleParams& params);
  // Any vehicle model; throws std::invalid_argument when it is null.
  explicit Rk4Plant(std::shared_ptr<const model::VehicleModel> vehicle);

  std::string_view name() const override { return "rk4"; }
  void reset(const model::RigidState& initial) override;
  // Throws std::invalid_argument for dt that is not positive and finite, PlantDiverged when the
  // tick would give a non-finite state (the state is left unchanged).
  void step(const model::ActuatorState& act, const model::Flow& flow, double dt) override;
  model::RigidState state() const override;
  // The RK4-weighted mean of nu_dot over the last tick, = (nu_end - nu_start) / dt.
  model::Vec6 last_acceleration() const override { return last_acceleration_; }

 private:
  struct Point {
    model::Vec3 position = model::Vec3::Zero();              // NED [m]
    Eigen::Vector4d attitude = Eigen::Vector4d(1, 0, 0, 0);  // quaternion (w, x, y, z), body -> NED
    model::Vec6 nu = model::Vec6::Zero();
  };
  Point derivative(const Point& x, const model::ActuatorState& act, const model::Flow& flow) const;
  static Point advance(const Point& x, const Point& slope, double h);

  std::shared_ptr<const model::VehicleModel> vehicle_;
  Point x_;
  model::Vec6 last_acceleration_ = model::Vec6::Zero();
};

}  // namespace divesim::physics
