// eta_dot = J(eta) nu (Fossen 2021 ch. 2): zyx Euler angles, NED.
#pragma once

#include "model/types.hpp"

namespace divesim::model {

Mat3 rotation_zyx(double phi, double theta, double psi);  // body -> NED (J_1)
Mat3 euler_rate_matrix(double phi, double theta);         // J_2 = T(phi, theta); singular at theta = ±90°
Vec6 eta_dot(const Vec6& eta, const Vec6& nu);
// Euler angles (phi, theta, psi) of a body->NED rotation matrix.
Vec3 euler_zyx(const Mat3& r);
// Wrap an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace divesim::model
