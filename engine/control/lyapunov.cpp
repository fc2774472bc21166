#include "control/lyapunov.hpp"

#include <stdexcept>

namespace divesim::control {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || q.rows() != n || q.cols() != n)
    throw std::invalid_argument("solve_lyapunov: A and Q must be square and of the same size");
  const Eigen::VectorXcd eigenvalues = a.eigenvalues();
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(eigenvalues[i].real() < 0.0))
      throw std::invalid_argument("solve_lyapunov: A is not Hurwitz (an eigenvalue has real part >= 0)");

  // vec(A^T P + P A) = (I kron A^T + A^T kron I) vec(P) for column-major vec. The systems here are
  // 2x2 to 4x4, so the n^2 x n^2 dense solve is cheaper than any Schur-based method to get right.
  const Eigen::MatrixXd at = a.transpose();
  Eigen::MatrixXd kron = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j) kron.block(i * n, j * n, n, n) += at;
      kron.block(i * n, j * n, n, n) += at(i, j) * Eigen::MatrixXd::Identity(n, n);
    }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(q.data(), n * n);
  const Eigen::VectorXd p_vec = kron.partialPivLu().solve(rhs);
  Eigen::MatrixXd p = Eigen::Map<const Eigen::MatrixXd>(p_vec.data(), n, n);
  return 0.5 * (p + p.transpose());
}

}  // namespace divesim::control
