// The component build-up model with REMUS 100's values (model::remus100_params) against the two
// trajectories of Fossen's MSS remus100.m (tests/data/remus100/README.md), on both plants. The
// measured worst differences are printed and recorded as test properties (README validation table).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "model/component_buildup.hpp"
#include "model/remus100.hpp"
#include "physics/bullet_plant.hpp"
#include "physics/rk4_plant.hpp"
#include "remus_reference.hpp"

namespace divesim::physics::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.01;

std::string data_file(const char* name) {
  return std::string(DIVESIM_SOURCE_DIR) + "/tests/data/remus100/" + name;
}

// DiveSim's rudder is MSS's delta_r with the opposite sign; the stern plane has the same sign.
model::ActuatorState mss_command(double delta_r_mss, double delta_s, double rpm) {
  model::ActuatorState a;
  a.rudder = -delta_r_mss;
  a.stern = delta_s;
  a.propeller_rpm = rpm;
  return a;
}

// ref1: from rest; rudder +5 deg (MSS) for t <= 100 s, stern -5 deg for t <= 50 s, 1525 rpm, through
// 0.1 s fin and 1 s propeller lags starting at zero.
Manoeuvre ref1() {
  Manoeuvre m;
  m.command = [](double t) {
    return mss_command(t <= 100.0 + 1e-9 ? 5.0 * kDeg : 0.0, t <= 50.0 + 1e-9 ? -5.0 * kDeg : 0.0, 1525.0);
  };
  m.fin_lag = 0.1;
  m.propeller_lag = 1.0;
  return m;
}

// ref2: from 1.5 m/s at 10 m, ideal actuators, 0.3 m/s current towards 45 deg.
Manoeuvre ref2() {
  Manoeuvre m;
  m.initial.eta(2) = 10.0;
  m.initial.nu(0) = 1.5;
  m.command = [](double t) {
    const double dr = t < 40.0 - 1e-9 ? 8.0 : (t < 80.0 - 1e-9 ? -8.0 : 0.0);
    double ds = 0.0;
    if (t >= 10.0 - 1e-9 && t < 50.0 - 1e-9) ds = 4.0;
    if (t >= 50.0 - 1e-9 && t < 90.0 - 1e-9) ds = -4.0;
    return mss_command(dr * kDeg, ds * kDeg, 1300.0);
  };
  const double vc = 0.3, beta = 45.0 * kDeg;  // MSS Vc, betaVc
  m.flow.current_ned = model::Vec3(vc * std::cos(beta), vc * std::sin(beta), 0.0);
  return m;
}

std::shared_ptr<const model::VehicleModel> remus(
    const model::ComponentBuildupParams& p = model::remus100_params()) {
  return std::make_shared<const model::ComponentBuildup>(p);
}

PlantOptions remus_world() {
  PlantOptions o;
  o.seabed = false;  // ref1 climbs through z = 0 (MSS has no free surface) and nothing is near a bottom
  o.hull_extents = model::Vec3(1.6, 0.19, 0.19);
  return o;
}

void report(const char* ref, const char* plant, const ReplayError& e) {
  std::printf("| %s | %s | %.2e m (t = %.1f s) | %.2e deg (t = %.1f s) | %.2e m/s (t = %.1f s) |\n", ref,
              plant, e.position, e.t_position, e.attitude / kDeg, e.t_attitude, e.speed, e.t_speed);
  const std::string key = std::string(ref) + "_" + plant;
  ::testing::Test::RecordProperty(key + "_position_m", std::to_string(e.position));
  ::testing::Test::RecordProperty(key + "_attitude_deg", std::to_string(e.attitude / kDeg));
  ::testing::Test::RecordProperty(key + "_speed_mps", std::to_string(e.speed));
}

class RemusValidation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ref1_rows_ = load_reference(data_file("ref1_openloop_from_rest_300s.csv"));
    ref2_rows_ = load_reference(data_file("ref2_ideal_current_200s.csv"));
  }
  static std::vector<ReferenceRow> ref1_rows_, ref2_rows_;
};
std::vector<ReferenceRow> RemusValidation::ref1_rows_, RemusValidation::ref2_rows_;

TEST_F(RemusValidation, ReferencesAreComplete) {
  ASSERT_EQ(ref1_rows_.size(), 3001u);
  ASSERT_EQ(ref2_rows_.size(), 2001u);
  EXPECT_DOUBLE_EQ(ref1_rows_.back().t, 300.0);
  EXPECT_DOUBLE_EQ(ref2_rows_.back().t, 200.0);
}

TEST_F(RemusValidation, Rk4MatchesRef2IdealActuatorsInCurrent) {
  Rk4Plant plant(remus());
  const ReplayError e = replay(plant, ref2(), ref2_rows_, kDt);
  report("ref2", "rk4", e);
  EXPECT_LT(e.position, 0.05);
  EXPECT_LT(e.attitude, 0.1 * kDeg);
  EXPECT_LT(e.speed, 0.005);
}

TEST_F(RemusValidation, Rk4MatchesRef1OpenLoopFromRest) {
  Rk4Plant plant(remus());
  const ReplayError e = replay(plant, ref1(), ref1_rows_, kDt);
  report("ref1", "rk4", e);
  EXPECT_LT(e.position, 1.0);
  EXPECT_LT(e.attitude, 0.3 * kDeg);
  EXPECT_LT(e.speed, 0.02);
}

// The driver's own discretisation (forward-Euler lags after each RK4 step of 0.02 s) isolates the
// model from the lag rule: what remains is the difference between the two models.
TEST_F(RemusValidation, Rk4WithTheDriversEulerLagsReproducesRef1) {
  Rk4Plant plant(remus());
  Manoeuvre m = ref1();
  m.euler_lags = true;
  const ReplayError e = replay(plant, m, ref1_rows_, 0.02);
  report("ref1_euler_lags_h0.02", "rk4", e);
  EXPECT_LT(e.position, 0.05);
  EXPECT_LT(e.attitude, 0.01 * kDeg);
  EXPECT_LT(e.speed, 0.001);
}

TEST_F(RemusValidation, BulletMatchesRef2IdealActuatorsInCurrent) {
  BulletPlant plant(remus(), remus_world());
  const ReplayError e = replay(plant, ref2(), ref2_rows_, kDt);
  report("ref2", "bullet", e);
  EXPECT_LT(e.position, 0.5);
  EXPECT_LT(e.attitude, 0.5 * kDeg);
}

TEST_F(RemusValidation, BulletMatchesRef1OpenLoopFromRest) {
  BulletPlant plant(remus(), remus_world());
  const ReplayError e = replay(plant, ref1(), ref1_rows_, kDt);
  report("ref1", "bullet", e);
  EXPECT_LT(e.position, 1.5);
  EXPECT_LT(e.attitude, 0.6 * kDeg);
}

// The validation can fail: one coefficient 5 % off (the stern planes' lift slope) puts the RK4
// replay of ref2 outside its tolerance.
TEST_F(RemusValidation, OneBrokenCoefficientFailsRef2) {
  model::ComponentBuildupParams p = model::remus100_params();
  p.stern.lift_slope *= 1.05;
  Rk4Plant plant(remus(p));
  const ReplayError e = replay(plant, ref2(), ref2_rows_, kDt);
  report("ref2_stern_cl_plus_5pc", "rk4", e);
  EXPECT_TRUE(e.position > 0.05 || e.attitude > 0.1 * kDeg || e.speed > 0.005);
}

}  // namespace
}  // namespace divesim::physics::testing
