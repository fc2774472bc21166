#include "model/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divesim::model {
namespace {

// Roots below 1e-10 of the largest are round-off of a root at s = 0 (an integrator): exactly 0.
void snap_to_zero(std::vector<std::complex<double>>& roots) {
  double largest = 0.0;
  for (const auto& r : roots) largest = std::max(largest, std::abs(r));
  for (auto& r : roots) {
    if (std::abs(r) <= 1e-10 * largest) r = 0.0;
  }
}

// The characteristic polynomial det(sI - A), from the eigenvalues.
Polynomial char_poly(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return Polynomial::Ones(1);
  const Eigen::VectorXcd ev = a.eigenvalues();
  std::vector<std::complex<double>> roots(ev.data(), ev.data() + ev.size());
  snap_to_zero(roots);
  return poly_from_roots(roots);
}

double max_abs(const Polynomial& p) {
  return p.size() == 0 ? 0.0 : p.cwiseAbs().maxCoeff();
}

}  // namespace

Polynomial poly_multiply(const Polynomial& a, const Polynomial& b) {
  Polynomial r = Polynomial::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    for (Eigen::Index j = 0; j < b.size(); ++j) r(i + j) += a(i) * b(j);
  }
  return r;
}

Polynomial poly_add(const Polynomial& a, const Polynomial& b) {
  const Eigen::Index n = std::max(a.size(), b.size());
  Polynomial r = Polynomial::Zero(n);
  r.tail(a.size()) += a;
  r.tail(b.size()) += b;
  return r;
}

Polynomial poly_from_roots(const std::vector<std::complex<double>>& roots) {
  Eigen::VectorXcd p = Eigen::VectorXcd::Ones(1);
  for (const auto& root : roots) {
    Eigen::VectorXcd next = Eigen::VectorXcd::Zero(p.size() + 1);
    next.head(p.size()) += p;
    next.tail(p.size()) -= root * p;
    p = next;
  }
  return p.real();
}

Polynomial poly_trim(const Polynomial& p, double rel) {
  const double tol = rel * max_abs(p);
  Eigen::Index first = 0;
  while (first + 1 < p.size() && std::abs(p(first)) <= tol) ++first;
  return p.tail(p.size() - first);
}

std::vector<std::complex<double>> poly_roots(const Polynomial& p_in) {
  Polynomial p = poly_trim(p_in, 0.0);
  std::vector<std::complex<double>> roots;
  // Exact zero coefficients at the end are exact roots at s = 0 (integrators), which the companion
  // matrix would return only to sqrt(eps) when repeated.
  while (p.size() > 1 && p(p.size() - 1) == 0.0) {
    roots.emplace_back(0.0, 0.0);
    p.conservativeResize(p.size() - 1);
  }
  const Eigen::Index n = p.size() - 1;
  if (n < 1 || p(0) == 0.0) return roots;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) companion(0, j) = -p(j + 1) / p(0);
  for (Eigen::Index i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd ev = companion.eigenvalues();
  roots.insert(roots.end(), ev.data(), ev.data() + ev.size());
  for (auto& r : roots) {  // a real root stays exactly real
    if (std::abs(r.imag()) <= 1e-12 * std::max(1.0, std::abs(r.real()))) r = {r.real(), 0.0};
  }
  snap_to_zero(roots);
  std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return roots;
}

std::complex<double> poly_value(const Polynomial& p, std::complex<double> s) {
  std::complex<double> v = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) v = v * s + p(i);
  return v;
}

TransferFunction TransferFunction::from_state_space(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                                    const Eigen::RowVectorXd& c) {
  TransferFunction tf;
  tf.den = char_poly(a);
  const Polynomial closed = char_poly(a - b * c);
  // The difference cancels s^n exactly; what is left of the higher powers is round-off.
  Polynomial num = closed - tf.den;
  const double scale = std::max(max_abs(tf.den), max_abs(closed));
  Eigen::Index first = 1;
  while (first + 1 < num.size() && std::abs(num(first)) <= 1e-10 * scale) ++first;
  tf.num = num.tail(num.size() - first);
  return tf.cancelled();
}

TransferFunction TransferFunction::from_zeros_poles(double k, const std::vector<std::complex<double>>& zeros,
                                                    const std::vector<std::complex<double>>& poles) {
  TransferFunction tf;
  tf.num = k * poly_from_roots(zeros);
  tf.den = poly_from_roots(poles);
  return tf;
}

double TransferFunction::gain() const {
  const Polynomial n = poly_trim(num, 0.0), d = poly_trim(den, 0.0);
  return n(0) / d(0);
}

int TransferFunction::integrators() const {
  const auto p = poles();
  double largest = 0.0;
  for (const auto& r : p) largest = std::max(largest, std::abs(r));
  int count = 0;
  for (const auto& r : p) count += std::abs(r) <= 1e-9 * std::max(largest, 1e-300) ? 1 : 0;
  return count;
}

std::optional<double> TransferFunction::dc_gain() const {
  if (integrators() > 0) return std::nullopt;
  return num(num.size() - 1) / den(den.size() - 1);
}

double TransferFunction::magnitude_db(double omega) const {
  return 20.0 * std::log10(std::abs(at({0.0, omega})));
}

double TransferFunction::phase_deg(double omega) const {
  // arg(k) + sum arg(j omega - z) - sum arg(j omega - p): each term is continuous for omega > 0 unless
  // a root sits on the positive imaginary axis.
  const std::complex<double> jw(0.0, omega);
  double phase = gain() < 0.0 ? -std::numbers::pi : 0.0;
  for (const auto& z : zeros()) phase += std::arg(jw - z);
  for (const auto& p : poles()) phase -= std::arg(jw - p);
  return phase * 180.0 / std::numbers::pi;
}

TransferFunction TransferFunction::from_cancelled_roots(double k, std::vector<std::complex<double>> z,
                                                        const std::vector<std::complex<double>>& p,
                                                        double rel) {
  std::vector<std::complex<double>> kept_poles;
  for (const auto& pole : p) {
    auto near = std::find_if(z.begin(), z.end(), [&](const std::complex<double>& zero) {
      return std::abs(zero - pole) <= rel * std::max(1.0, std::abs(pole));
    });
    if (near != z.end()) {
      z.erase(near);
    } else {
      kept_poles.push_back(pole);
    }
  }
  return from_zeros_poles(k, z, kept_poles);
}

TransferFunction TransferFunction::cancelled(double rel) const {
  return from_cancelled_roots(gain(), zeros(), poles(), rel);
}

TransferFunction series(const TransferFunction& a, const TransferFunction& b, double rel) {
  auto z = a.zeros(), p = a.poles();
  for (const auto& r : b.zeros()) z.push_back(r);
  for (const auto& r : b.poles()) p.push_back(r);
  return TransferFunction::from_cancelled_roots(a.gain() * b.gain(), z, p, rel);
}

TransferFunction TransferFunction::operator*(const TransferFunction& other) const {
  return {poly_multiply(num, other.num), poly_multiply(den, other.den)};
}

TransferFunction TransferFunction::operator*(double k) const {
  return {num * k, den};
}

}  // namespace divesim::model
