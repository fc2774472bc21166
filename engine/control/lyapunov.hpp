// The continuous Lyapunov equation A^T P + P A = -Q, solved (not looked up) for the Lyapunov-rule
// MRAC (model.md §3a), so P follows omega_m when it is retuned.
#pragma once

#include <Eigen/Dense>

namespace divesim::control {

// Unique symmetric solution for a Hurwitz A (every eigenvalue in the open left half plane) and a
// symmetric Q. Throws std::invalid_argument when A is not square, not Hurwitz, or sizes differ.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q);

}  // namespace divesim::control
