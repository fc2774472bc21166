#include "model/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::model {

Mat3 rotation_zyx(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Mat3 r;
  r << cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st,  //
      sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf,   //
      -st, ct * sf, ct * cf;
  return r;
}

Mat3 euler_rate_matrix(double phi, double theta) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), tt = std::tan(theta);
  Mat3 t;
  t << 1.0, sf * tt, cf * tt,  //
      0.0, cf, -sf,            //
      0.0, sf / ct, cf / ct;
  return t;
}

Vec6 eta_dot(const Vec6& eta, const Vec6& nu) {
  Vec6 out;
  out.head<3>() = rotation_zyx(eta(3), eta(4), eta(5)) * nu.head<3>();
  out.tail<3>() = euler_rate_matrix(eta(3), eta(4)) * nu.tail<3>();
  return out;
}

Vec3 euler_zyx(const Mat3& r) {
  // Clamp: rounding can push |r(2,0)| a hair above 1 at theta = ±90°.
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(s), std::atan2(r(1, 0), r(0, 0))};
}

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

}  // namespace divesim::model
