#include "model/linearization.hpp"

#include <algorithm>
#include <cmath>

namespace divesim::model {
namespace {

// Central differences are taken with this step: small enough that the quadratic terms (w|w|, q|q|)
// contribute below 1e-9 relative.
constexpr double kStep = 1e-6;

// The model's nu_dot at the trim with the perturbation applied: d[k] adds to nu(k) for k < 6, to
// eta(3 + k - 6) (phi, theta) for k = 6, 7, to stern (8) and rudder (9).
Vec6 perturbed(const VehicleModel& model, const Trim& trim, int k, double d) {
  Vec6 eta = trim.eta(), nu = trim.nu();
  ActuatorState act = trim.act;
  if (k < 6) {
    nu(k) += d;
  } else if (k < 8) {
    eta(3 + k - 6) += d;
  } else if (k == 8) {
    act.stern += d;
  } else {
    act.rudder += d;
  }
  return model.acceleration(eta, nu, act, Flow{});
}

Vec6 derivative(const VehicleModel& model, const Trim& trim, int k) {
  return (perturbed(model, trim, k, kStep) - perturbed(model, trim, k, -kStep)) / (2.0 * kStep);
}

constexpr int kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5, kPhi = 6, kTheta = 7, kStern = 8, kRudder = 9;

// The level-flight heave for a pitch, roll and sway: z_dot = -u s_theta + v c_theta s_phi +
// w c_theta c_phi = 0.
double level_heave(double u, double v, double theta, double phi) {
  return (u * std::sin(theta) - v * std::cos(theta) * std::sin(phi)) / (std::cos(theta) * std::cos(phi));
}

double& propulsion_of(ActuatorState& act, Propulsion p) {
  return p == Propulsion::Thrust ? act.thrust : act.propeller_rpm;
}

}  // namespace

Vec6 Trim::eta() const {
  Vec6 eta = Vec6::Zero();
  eta(2) = depth;
  eta(3) = roll;
  eta(4) = pitch;
  return eta;
}

Vec6 Trim::nu() const {
  Vec6 nu = Vec6::Zero();
  nu(0) = speed;
  nu(1) = sway;
  nu(2) = heave;
  return nu;
}

Trim find_trim(const VehicleModel& model, double speed, double depth, Propulsion propulsion,
               double propulsion_max) {
  Trim trim;
  trim.speed = speed;
  trim.depth = depth;
  auto residual = [&](const Trim& t) { return model.acceleration(t.eta(), t.nu(), t.act, Flow{}); };
  // The propulsion that holds u at zero fins and attitude: u_dot increases with it.
  double lo = 0.0, hi = propulsion_max;
  for (int i = 0; i < 100; ++i) {
    Trim t = trim;
    propulsion_of(t.act, propulsion) = 0.5 * (lo + hi);
    (residual(t)(0) < 0 ? lo : hi) = propulsion_of(t.act, propulsion);
  }
  propulsion_of(trim.act, propulsion) = 0.5 * (lo + hi);

  // Newton on y = [propulsion, stern, theta, rudder, phi, v] with w from level flight.
  auto apply = [&](Trim& t, const Eigen::Matrix<double, 6, 1>& y) {
    propulsion_of(t.act, propulsion) = y(0);
    t.act.stern = y(1);
    t.pitch = y(2);
    t.act.rudder = y(3);
    t.roll = y(4);
    t.sway = y(5);
    t.heave = level_heave(t.speed, t.sway, t.pitch, t.roll);
  };
  Eigen::Matrix<double, 6, 1> y;
  y << propulsion_of(trim.act, propulsion), 0, 0, 0, 0, 0;
  const double scale[6] = {std::max(1.0, std::abs(y(0))), 1, 1, 1, 1, 1};
  for (int iteration = 0; iteration < 50; ++iteration) {
    apply(trim, y);
    const Vec6 r = residual(trim);
    trim.residual = r.norm();
    if (trim.residual < 1e-9) break;
    Mat6 jac;
    for (int k = 0; k < 6; ++k) {
      const double h = 1e-6 * scale[k];
      Eigen::Matrix<double, 6, 1> yp = y, ym = y;
      yp(k) += h;
      ym(k) -= h;
      Trim tp = trim, tm = trim;
      apply(tp, yp);
      apply(tm, ym);
      jac.col(k) = (residual(tp) - residual(tm)) / (2.0 * h) * scale[k];
    }
    // The least-norm step in scaled unknowns: unknowns that move nothing (a model without
    // sideslip derivatives) stay where they are.
    const Eigen::Matrix<double, 6, 1> step = jac.completeOrthogonalDecomposition().solve(-r);
    for (int k = 0; k < 6; ++k) y(k) += step(k) * scale[k];
  }
  apply(trim, y);
  trim.residual = residual(trim).norm();
  trim.converged = trim.residual < 1e-9;
  return trim;
}

DivePlaneLinear linearize_dive_plane(const VehicleModel& model, const Trim& trim) {
  DivePlaneLinear lin;
  lin.A.setZero();
  lin.B.setZero();
  const int columns[3] = {kW, kQ, kTheta};
  for (int j = 0; j < 3; ++j) {
    const Vec6 d = derivative(model, trim, columns[j]);
    lin.A(0, j) = d(2);
    lin.A(1, j) = d(4);
  }
  const Vec6 ds = derivative(model, trim, kStern);
  lin.B(0) = ds(2);
  lin.B(1) = ds(4);
  const double ct = std::cos(trim.pitch), st = std::sin(trim.pitch);
  const double cp = std::cos(trim.roll), sp = std::sin(trim.roll);
  lin.A(2, 1) = cp;  // theta_dot = q cos(phi) - r sin(phi)
  // z_dot = -u sin(theta) + v cos(theta) sin(phi) + w cos(theta) cos(phi) (= w - U theta when level)
  lin.A(3, 0) = ct * cp;
  lin.A(3, 2) = -trim.speed * ct - trim.sway * st * sp - trim.heave * st * cp;
  return lin;
}

DivePlaneLinear linearize_dive_plane(const VehicleModel& model, double speed) {
  Trim trim;
  trim.speed = speed;
  return linearize_dive_plane(model, trim);
}

LateralLinear linearize_lateral(const VehicleModel& model, const Trim& trim) {
  LateralLinear lin;
  lin.A.setZero();
  lin.B.setZero();
  const int columns[4] = {kV, kP, kR, kPhi};
  for (int j = 0; j < 4; ++j) {
    const Vec6 d = derivative(model, trim, columns[j]);
    lin.A(0, j) = d(1);
    lin.A(1, j) = d(3);
    lin.A(2, j) = d(5);
  }
  const Vec6 dr = derivative(model, trim, kRudder);
  lin.B(0) = dr(1);
  lin.B(1) = dr(3);
  lin.B(2) = dr(5);
  // phi_dot = p + (q sin(phi) + r cos(phi)) tan(theta)
  lin.A(3, 1) = 1.0;
  lin.A(3, 2) = std::cos(trim.roll) * std::tan(trim.pitch);
  return lin;
}

TransferFunction stern_to_pitch(const DivePlaneLinear& lin) {
  // theta does not feed back through z: the [w q theta] block is the whole of it.
  return TransferFunction::from_state_space(lin.A.topLeftCorner<3, 3>(), lin.B.head<3>(),
                                            Eigen::RowVector3d(0, 0, 1));
}

TransferFunction stern_to_depth(const DivePlaneLinear& lin) {
  return TransferFunction::from_state_space(lin.A, lin.B, Eigen::RowVector4d(0, 0, 0, 1));
}

TransferFunction rudder_to_yaw_rate(const LateralLinear& lin) {
  return TransferFunction::from_state_space(lin.A, lin.B, Eigen::RowVector4d(0, 0, 1, 0));
}

PitchTransferFunction pitch_transfer_function(const DivePlaneLinear& lin) {
  const TransferFunction tf = stern_to_pitch(lin);
  // Numerator b1 s + b0 (b2 = 0: delta_s reaches theta through q), monic cubic denominator.
  Polynomial num = Polynomial::Zero(2);
  num.tail(std::min<Eigen::Index>(2, tf.num.size())) = tf.num.tail(std::min<Eigen::Index>(2, tf.num.size()));
  return {num(0), num(1), tf.den(1), tf.den(2), tf.den(3)};
}

std::array<double, 3> PitchTransferFunction::poles_real() const {
  Polynomial den(4);
  den << 1.0, a2, a1, a0;
  const auto roots = poly_roots(den);
  std::array<double, 3> re{roots[0].real(), roots[1].real(), roots[2].real()};
  std::sort(re.begin(), re.end());
  return re;
}

}  // namespace divesim::model
