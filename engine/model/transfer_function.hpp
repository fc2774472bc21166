// Single-input single-output transfer functions G(s) = num(s)/den(s) with real coefficients: built
// from a state-space model (x_dot = A x + B u, y = C x), multiplied, closed into loops, and evaluated
// on the imaginary axis for Bode plots and stability margins (model/loop_margins.hpp). Polynomials are
// coefficient vectors in descending powers of s; den is monic. Pure maths on Eigen.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <vector>

namespace divesim::model {

using Polynomial = Eigen::VectorXd;  // descending powers: p(0) s^n + ... + p(n)

Polynomial poly_multiply(const Polynomial& a, const Polynomial& b);
Polynomial poly_add(const Polynomial& a, const Polynomial& b);  // right-aligned (same powers added)
// The monic polynomial with these roots (complex roots in conjugate pairs; the imaginary residue of
// the expansion is dropped).
Polynomial poly_from_roots(const std::vector<std::complex<double>>& roots);
// Roots of p (leading zeros ignored), from the companion matrix, sorted by real part then imaginary.
std::vector<std::complex<double>> poly_roots(const Polynomial& p);
std::complex<double> poly_value(const Polynomial& p, std::complex<double> s);
// p without leading coefficients below rel * max|p| (the round-off of a cancelled term).
Polynomial poly_trim(const Polynomial& p, double rel = 1e-9);

struct TransferFunction {
  Polynomial num = Polynomial::Zero(1);
  Polynomial den = Polynomial::Ones(1);

  // C (sI - A)^-1 B of a SISO state-space model (no direct term). For a rank-one output,
  // det(sI - A + B C) = det(sI - A) (1 + C (sI - A)^-1 B), so the numerator is the difference of the
  // two characteristic polynomials (both from eigenvalues). Modes the input does not reach or the
  // output does not see (pole-zero pairs within 1e-6) are cancelled.
  static TransferFunction from_state_space(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                           const Eigen::RowVectorXd& c);
  // k (s - z1)(s - z2).../((s - p1)(s - p2)...).
  static TransferFunction from_zeros_poles(double k, const std::vector<std::complex<double>>& zeros,
                                           const std::vector<std::complex<double>>& poles);

  std::vector<std::complex<double>> poles() const { return poly_roots(den); }
  std::vector<std::complex<double>> zeros() const { return poly_roots(num); }
  // The leading coefficient ratio k of the zero-pole-gain form.
  double gain() const;
  // G(0), or nothing when G has a pole at s = 0 (an integrator): then the DC gain is infinite.
  std::optional<double> dc_gain() const;
  // Poles at s = 0 (|p| below 1e-9 of the largest pole, or exactly zero).
  int integrators() const;
  std::complex<double> at(std::complex<double> s) const { return poly_value(num, s) / poly_value(den, s); }

  // |G(j omega)| in dB and its phase in degrees, continuous in omega (the sum of the factors' angles,
  // so it does not wrap at +-180 deg), for omega > 0.
  double magnitude_db(double omega) const;
  double phase_deg(double omega) const;

  // The same without the pole-zero pairs closer than rel * max(1, |pole|) (a loop built from
  // rational parts repeats factors of its plant in numerator and denominator).
  TransferFunction cancelled(double rel = 1e-6) const;
  // k (s - z)/(s - p) of the roots given, without the pairs closer than rel * max(1, |pole|).
  static TransferFunction from_cancelled_roots(double k, std::vector<std::complex<double>> zeros,
                                               const std::vector<std::complex<double>>& poles, double rel);

  TransferFunction operator*(const TransferFunction& other) const;
  TransferFunction operator*(double k) const;
};

// a b in series, the common roots cancelled. The roots come from each factor's own polynomial, so a
// root repeated across factors is found to the accuracy of its multiplicity within one factor
// (a triple root to about 1e-5), hence the default tolerance.
TransferFunction series(const TransferFunction& a, const TransferFunction& b, double rel = 1e-4);

}  // namespace divesim::model
