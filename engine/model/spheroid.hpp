// Mass properties of a prolate spheroid (semi-axes a > b along x and y = z) filled with, and moving in,
// water of density rho: the rigid body (Fossen 2021, §8.4) and Imlay's (1961) added mass. Rigid-body
// matrices are about the body origin with the CG at r_G (Fossen 2021 eq. 3.44: H^T M_CG H).
#pragma once

#include "model/types.hpp"

namespace divesim::model {

struct SpheroidBody {
  double mass = 0;                 // m = 4/3 pi rho a b^2 [kg]
  Vec3 inertia_cg = Vec3::Zero();  // I_x = 2/5 m b^2, I_y = I_z = 1/5 m (a^2 + b^2) [kg m^2]
};
SpheroidBody spheroid_body(double a, double b, double rho);

Mat3 cross_matrix(const Vec3& a);  // S(a): S(a) x = a cross x

// M_RB = H^T diag(m, m, m, I_cg) H, H = [I, S(r_G)^T; 0, I].
Mat6 rigid_body_mass_about_origin(const SpheroidBody& body, const Vec3& r_G);
// C_RB(omega) = H^T [m S(omega), 0; 0, -S(I_cg omega)] H: the parametrisation independent of the
// linear velocity, skew-symmetric.
Mat6 rigid_coriolis_about_origin(const SpheroidBody& body, const Vec3& r_G, const Vec3& omega);

// Imlay's diagonal added mass: m k1, m k2, m k2, roll_ratio I_x, k' I_y, k' I_y, with Lamb's k-factors
// of the spheroid (m, I_x, I_y of the spheroid at this rho). Requires a > b > 0.
Mat6 imlay_added_mass(double a, double b, double rho, double roll_ratio);

// C_A(nu_r) of a symmetric M_A (Fossen 2021 eq. 6.43): [0, -S(a1); -S(a1), -S(a2)], [a1; a2] = M_A nu_r.
Mat6 added_coriolis(const Mat6& m_a, const Vec6& nu_r);

}  // namespace divesim::model
