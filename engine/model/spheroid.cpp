#include "model/spheroid.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace divesim::model {

SpheroidBody spheroid_body(double a, double b, double rho) {
  SpheroidBody s;
  s.mass = 4.0 / 3.0 * std::numbers::pi * rho * a * b * b;
  s.inertia_cg = Vec3(0.4 * s.mass * b * b, 0.2 * s.mass * (a * a + b * b), 0.2 * s.mass * (a * a + b * b));
  return s;
}

Mat3 cross_matrix(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

Mat6 rigid_body_mass_about_origin(const SpheroidBody& body, const Vec3& r_G) {
  // H^T diag(mI, I_cg) H = [mI, -m S; m S, I_cg - m S^2] with S = S(r_G) (S^T = -S).
  const Mat3 s = cross_matrix(r_G);
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = body.mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -body.mass * s;
  m.bottomLeftCorner<3, 3>() = body.mass * s;
  m.bottomRightCorner<3, 3>() = Mat3(body.inertia_cg.asDiagonal()) - body.mass * s * s;
  return m;
}

Mat6 rigid_coriolis_about_origin(const SpheroidBody& body, const Vec3& r_G, const Vec3& omega) {
  // H^T blockdiag(A, B) H = [A, A S^T; S A, S A S^T + B] with A = m S(omega), B = -S(I_cg omega).
  const Mat3 s = cross_matrix(r_G);
  const Mat3 a = body.mass * cross_matrix(omega);
  const Mat3 b = -cross_matrix(body.inertia_cg.cwiseProduct(omega));
  const Mat3 as_t = -a * s;
  Mat6 c;
  c.topLeftCorner<3, 3>() = a;
  c.topRightCorner<3, 3>() = as_t;
  c.bottomLeftCorner<3, 3>() = s * a;
  c.bottomRightCorner<3, 3>() = s * as_t + b;
  return c;
}

Mat6 imlay_added_mass(double a, double b, double rho, double roll_ratio) {
  if (!(b > 0.0) || !(a > b)) throw std::invalid_argument("imlay_added_mass: needs semi-axes a > b > 0");
  const SpheroidBody s = spheroid_body(a, b, rho);
  // Lamb's k-factors from the eccentricity e (Fossen 2021 §8.4.2; Imlay 1961).
  const double e = std::sqrt(1.0 - (b / a) * (b / a));
  const double e2 = e * e, e3 = e2 * e;
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * log_term - e);
  const double beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * log_term;
  const double k1 = alpha0 / (2.0 - alpha0);
  const double k2 = beta0 / (2.0 - beta0);
  const double k_prime =
      e2 * e2 * (beta0 - alpha0) / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * (beta0 - alpha0)));
  Mat6 m = Mat6::Zero();
  m(0, 0) = s.mass * k1;
  m(1, 1) = s.mass * k2;
  m(2, 2) = s.mass * k2;
  m(3, 3) = roll_ratio * s.inertia_cg.x();
  m(4, 4) = k_prime * s.inertia_cg.y();
  m(5, 5) = k_prime * s.inertia_cg.y();
  return m;
}

Mat6 added_coriolis(const Mat6& m_a, const Vec6& nu_r) {
  const Vec6 a = m_a * nu_r;
  Mat6 c = Mat6::Zero();
  c.topRightCorner<3, 3>() = -cross_matrix(a.head<3>());
  c.bottomLeftCorner<3, 3>() = -cross_matrix(a.head<3>());
  c.bottomRightCorner<3, 3>() = -cross_matrix(a.tail<3>());
  return c;
}

}  // namespace divesim::model
