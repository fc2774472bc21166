// Plants by name, and the divergence contract shared by both kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/plant_diverged.hpp"
#include "physics/plant_factory.hpp"
#include "support/infante.hpp"

namespace divesim::physics::testing {
namespace {

TEST(PlantFactory, BuildsEachKindByName) {
  ASSERT_EQ(plant_kinds().size(), 3u);  // bullet, rk4, thesis_tf
  EXPECT_EQ(plant_kinds().front(), kDefaultPlantKind);
  EXPECT_EQ(kDefaultPlantKind, "bullet");
  for (const std::string_view kind : plant_kinds()) {
    EXPECT_EQ(make_plant(kind, divesim::testing::infante())->name(), kind);
  }
}

TEST(PlantFactory, UnknownKindListsTheValidOnes) {
  try {
    make_plant("ode45", divesim::testing::infante());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ode45"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bullet"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rk4"), std::string::npos) << msg;
  }
}

class EachPlant : public ::testing::TestWithParam<std::string> {};

TEST_P(EachPlant, DivergenceIsReportedAndTheLastFiniteStateKept) {
  auto plant = make_plant(GetParam(), divesim::testing::infante());
  model::RigidState s0;
  s0.eta(2) = 30.0;
  s0.nu(0) = 1.0;
  plant->reset(s0);
  plant->step({}, {}, 0.01);
  const model::RigidState before = plant->state();
  model::Flow poisoned;
  poisoned.current_ned.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plant->step({}, poisoned, 0.01), PlantDiverged);
  EXPECT_EQ(plant->state().eta, before.eta);
  EXPECT_EQ(plant->state().nu, before.nu);
  // ...and it carries on from there once the input is sane again.
  plant->step({}, {}, 0.01);
  EXPECT_TRUE(plant->state().eta.allFinite());
  EXPECT_GT(plant->state().eta(0), before.eta(0));
}

TEST_P(EachPlant, LastAccelerationIsTheMeanOverTheTick) {
  auto plant = make_plant(GetParam(), divesim::testing::infante());
  model::RigidState s0;
  s0.eta(2) = 30.0;
  s0.nu(0) = 0.5;
  plant->reset(s0);
  const double dt = 0.01;
  plant->step({0.1, 0.0, 100.0}, {}, dt);
  const model::Vec6 expected = (plant->state().nu - s0.nu) / dt;
  EXPECT_LT((plant->last_acceleration() - expected).norm(), 1e-9);
  // Surge from 100 N at 0.5 m/s: (100 - 35.4 * 0.25 - fin drag) / (m - X_udot) ~ 0.038 m/s^2.
  EXPECT_NEAR(plant->last_acceleration()(0), (100.0 - 35.4 * 0.25) / 2376.4, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Plants, EachPlant, ::testing::Values("bullet", "rk4"),
                         [](const ::testing::TestParamInfo<std::string>& kind) { return kind.param; });

}  // namespace
}  // namespace divesim::physics::testing
