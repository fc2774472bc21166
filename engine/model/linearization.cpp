#include "model/linearization.hpp"

#include <algorithm>
#include <cmath>

namespace divesim::model {
namespace {

// Characteristic polynomial s^3 + c2 s^2 + c1 s + c0 of a 3x3 matrix.
Eigen::Vector3d char_poly(const Eigen::Matrix3d& a) {
  const double tr = a.trace();
  const double minors = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0) + a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0) +
                        a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  return {a.determinant() * -1.0, minors, -tr};  // c0, c1, c2
}

}  // namespace

DivePlaneLinear linearize_dive_plane(const Hydrodynamics& hydro, double speed) {
  // Central differences of the implemented 6-DOF acceleration about straight, level flight at u = U.
  // Step sizes are small enough that the quadratic terms (w|w|, q|q|) contribute below 1e-9 relative.
  const double h = 1e-6;
  const ActuatorState level{};
  const Flow still{};
  auto accel = [&](double w, double q, double theta, double ds) {
    Vec6 eta = Vec6::Zero();
    eta(4) = theta;
    Vec6 nu = Vec6::Zero();
    nu(0) = speed;
    nu(2) = w;
    nu(4) = q;
    ActuatorState act = level;
    act.stern = ds;
    const Vec6 a = hydro.acceleration(eta, nu, act, still);
    return Eigen::Vector2d(a(2), a(4));  // (w_dot, q_dot)
  };
  auto diff = [&](int k) {
    double p[4] = {0, 0, 0, 0}, m[4] = {0, 0, 0, 0};
    p[k] = h;
    m[k] = -h;
    return Eigen::Vector2d((accel(p[0], p[1], p[2], p[3]) - accel(m[0], m[1], m[2], m[3])) / (2.0 * h));
  };
  DivePlaneLinear lin;
  lin.A.setZero();
  lin.B.setZero();
  for (int k = 0; k < 3; ++k) lin.A.block<2, 1>(0, k) = diff(k);
  lin.B.head<2>() = diff(3);
  lin.A(2, 1) = 1.0;  // theta_dot = q (phi = 0)
  lin.A(3, 0) = 1.0;  // z_dot = -u sin(theta) + w cos(theta) ~ w - U theta
  lin.A(3, 2) = -speed;
  return lin;
}

PitchTransferFunction pitch_transfer_function(const DivePlaneLinear& lin) {
  // theta/delta = C (sI - A)^-1 B with C = [0 0 1] on the [w q theta] subsystem. For a rank-one output,
  // det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B), so the numerator is the difference of the two
  // characteristic polynomials.
  const Eigen::Matrix3d a = lin.A.topLeftCorner<3, 3>();
  const Eigen::Vector3d b = lin.B.head<3>();
  Eigen::RowVector3d c(0.0, 0.0, 1.0);
  const Eigen::Vector3d den = char_poly(a);
  const Eigen::Vector3d closed = char_poly(a - b * c);
  const Eigen::Vector3d num = closed - den;  // b0, b1, b2 (b2 = 0: delta_s reaches theta through q)
  PitchTransferFunction tf;
  tf.b0 = num(0);
  tf.b1 = num(1);
  tf.a0 = den(0);
  tf.a1 = den(1);
  tf.a2 = den(2);
  return tf;
}

std::array<double, 3> PitchTransferFunction::poles_real() const {
  Eigen::Matrix3d companion;
  companion << 0, 1, 0,  //
      0, 0, 1,           //
      -a0, -a1, -a2;
  const Eigen::Vector3cd ev = companion.eigenvalues();
  std::array<double, 3> re{ev(0).real(), ev(1).real(), ev(2).real()};
  std::sort(re.begin(), re.end());
  return re;
}

}  // namespace divesim::model
