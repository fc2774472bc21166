// Both plants driven through the VehicleModel interface: the coefficient-table INFANTE gives the
// same numbers either way, and the component build-up REMUS 100 runs on Bullet with the same
// first-order convergence to the RK4 reference as INFANTE.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "model/component_buildup.hpp"
#include "model/hydrodynamics.hpp"
#include "model/remus100.hpp"
#include "physics/bullet_plant.hpp"
#include "physics/plant_factory.hpp"
#include "physics/rk4_plant.hpp"
#include "plant_runs.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing::vehicle_model_plants {
namespace {

model::ActuatorState infante_manoeuvre(double t) {
  return {t < 10.0 - 1e-9 ? 10.0 * kDeg : -10.0 * kDeg, 10.0 * kDeg, 100.0};
}

model::RigidState infante_start() {
  model::RigidState s;
  s.eta(2) = 100.0;
  s.nu(0) = 0.5;
  return s;
}

void expect_identical(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    EXPECT_EQ(a.states[i].eta, b.states[i].eta) << "t = " << a.t[i];
    EXPECT_EQ(a.states[i].nu, b.states[i].nu) << "t = " << a.t[i];
  }
}

TEST(VehicleModelPlants, InfanteThroughTheInterfaceIsBitIdentical) {
  const model::VehicleParams p = divesim::testing::infante();
  const auto model = std::make_shared<const model::Hydrodynamics>(p);
  Rk4Plant rk4_params(p), rk4_model(model);
  expect_identical(run(rk4_params, infante_start(), infante_manoeuvre, 0.01, 20.0, 1.0),
                   run(rk4_model, infante_start(), infante_manoeuvre, 0.01, 20.0, 1.0));
  BulletPlant bullet_params(p, PlantOptions{}), bullet_model(model, PlantOptions{});
  expect_identical(run(bullet_params, infante_start(), infante_manoeuvre, 0.005, 20.0, 1.0),
                   run(bullet_model, infante_start(), infante_manoeuvre, 0.005, 20.0, 1.0));
}

TEST(VehicleModelPlants, FactoryBuildsEitherPlantFromAModel) {
  const auto remus = std::make_shared<const model::ComponentBuildup>(model::remus100_params());
  EXPECT_EQ(make_plant("rk4", remus)->name(), "rk4");
  EXPECT_EQ(make_plant("bullet", remus)->name(), "bullet");
  EXPECT_THROW(make_plant("euler", remus), std::invalid_argument);
  EXPECT_THROW(Rk4Plant(std::shared_ptr<const model::VehicleModel>{}), std::invalid_argument);
  EXPECT_THROW(BulletPlant(std::shared_ptr<const model::VehicleModel>{}, PlantOptions{}),
               std::invalid_argument);
}

model::ActuatorState remus_manoeuvre(double t) {
  model::ActuatorState a;
  a.rudder = 8.0 * kDeg;
  a.stern = t < 20.0 - 1e-9 ? 4.0 * kDeg : -4.0 * kDeg;
  a.propeller_rpm = 1300.0;
  return a;
}

TEST(VehicleModelPlants, RemusOnBulletConvergesToRk4AtFirstOrder) {
  const auto remus = std::make_shared<const model::ComponentBuildup>(model::remus100_params());
  model::RigidState start;
  start.eta(2) = 10.0;
  start.nu(0) = 1.5;
  PlantOptions world;
  world.hull_extents = model::Vec3(1.6, 0.19, 0.19);
  Rk4Plant rk4(remus);
  const Trajectory ref = run(rk4, start, remus_manoeuvre, 0.0025, 60.0, 1.0);
  double previous = 0.0;
  for (const double dt : {0.02, 0.01, 0.005}) {
    BulletPlant bullet(remus, world);
    const TrajectoryError e = compare(run(bullet, start, remus_manoeuvre, dt, 60.0, 1.0), ref);
    EXPECT_EQ(bullet.diagnostics().seabed_contact_points, 0);
    if (previous > 0.0) {
      EXPECT_GT(previous / e.position, 1.7) << "dt = " << dt;
      EXPECT_LT(previous / e.position, 2.3) << "dt = " << dt;
    }
    previous = e.position;
  }
  EXPECT_LT(previous, 0.2);
}

}  // namespace
}  // namespace divesim::physics::testing::vehicle_model_plants
