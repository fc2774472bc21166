// The surge-speed hold on INFANTE's surge equation (m - X_udot) u_dot = T + X_uu u|u|.
#include <gtest/gtest.h>

#include <cmath>

#include "control/speed_hold.hpp"

namespace divesim::control {
namespace {

struct Surge {
  double u;
  double step(double thrust, double dt) {
    const double mass = 2234.5 + 141.9, x_uu = -35.4;
    u += dt * (thrust + x_uu * u * std::abs(u)) / mass;
    return u;
  }
};

TEST(SpeedHold, HoldsHalfAMetrePerSecondWithTheModelMdThrust) {
  SpeedHold hold;
  Surge s{0.5};
  double thrust = 0;
  for (int k = 0; k < 10000; ++k) thrust = hold.update(0.5, s.step(thrust, 0.02), 0.02);
  EXPECT_NEAR(s.u, 0.5, 1e-6);
  EXPECT_NEAR(thrust, 8.85, 0.01);  // model.md §2.3
}

TEST(SpeedHold, StepsToOneMetrePerSecondWithoutOvershootEvenWithADragError) {
  SpeedHold hold;
  hold.set("X_uu", -35.4 / 1.2);  // the controller's drag is 20 % low
  Surge s{0.5};
  double thrust = 0, peak = 0, settle = -1;
  for (int k = 0; k < 15000; ++k) {
    thrust = hold.update(1.0, s.step(thrust, 0.02), 0.02);
    peak = std::max(peak, s.u);
    if (std::abs(s.u - 1.0) > 0.02) settle = (k + 1) * 0.02;
  }
  EXPECT_NEAR(s.u, 1.0, 1e-4);
  EXPECT_LT(peak, 1.005);
  EXPECT_LT(settle, 60.0);
}

TEST(SpeedHold, RespectsThrustLimitsWithoutWindingUp) {
  SpeedHold hold;
  hold.set("thrust_max", 20.0);  // too little for 1.5 m/s (needs 80 N)
  Surge s{0.5};
  double thrust = 0;
  for (int k = 0; k < 10000; ++k) {
    thrust = hold.update(1.5, s.step(thrust, 0.02), 0.02);
    EXPECT_LE(thrust, 20.0);
  }
  std::vector<double> v(hold.signals().size());
  hold.signal_values(v);
  EXPECT_EQ(v[4], 1.0);            // thrust_clamped
  EXPECT_LT(std::abs(v[1]), 1.0);  // the integral stayed small while clamped
  // Asked for 0.5 m/s again, it comes back within a minute (no wound-up integral to unwind).
  double back = -1;
  for (int k = 0; k < 10000; ++k) {
    thrust = hold.update(0.5, s.step(thrust, 0.02), 0.02);
    if (std::abs(s.u - 0.5) > 0.02) back = (k + 1) * 0.02;
  }
  EXPECT_LT(back, 150.0);
  EXPECT_THROW(hold.set("thrust_min", 50.0), std::invalid_argument);  // above thrust_max
  EXPECT_EQ(hold.get("thrust_min"), 0.0);
}

}  // namespace
}  // namespace divesim::control
