// Strip model of the wave loads (docs/model.md §5): the uniform hull filters head seas by
// sin(kL/2)/(kL/2), beam seas not at all; the pitch moment's sign; the water rotation formula of the
// brief; dry and deep hulls.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "env_test_support.hpp"
#include "model/kinematics.hpp"
#include "world/hull_strips.hpp"

namespace divesim::world {
namespace {

using test_support::kG;
using test_support::kPi;
using test_support::pose;
constexpr double kL = 4.215, kRho = 1030.0, kVolume = 2234.5 / 1030.0, kZwdot = -4617.0;

StripCoefficients infante_strips() {
  return {kRho, -141.9, -1715.4, kZwdot};
}

// Amplitude of a quantity that oscillates as A cos(-w t + phi): from two samples a quarter period apart.
template <class F>
double amplitude(F value_at, double omega) {
  const double a = value_at(0.0), b = value_at(0.5 * kPi / omega);
  return std::hypot(a, b);
}

TEST(Strip, UniformHullInHeadSeasFiltersBySinc) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const double z = 5.0;
  for (double lambda_over_l : {1.0, 1.25, 1.5, 2.0, 4.0, 10.0, 40.0}) {
    const double k = 2.0 * kPi / (lambda_over_l * kL);
    const double omega = std::sqrt(k * kG);
    const WaveField field({regular_wave(0.3, 2.0 * kPi / omega, 0.0, 0.0, kG)});
    const double fz = amplitude(
        [&](double t) {
          return strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), t).wrench_body(2);
        },
        omega);
    // Long-wave limit: the whole hull's (rho V - Z_wdot) times the vertical orbital acceleration.
    const double full = (kRho * kVolume - kZwdot) * 0.3 * omega * omega * std::exp(-k * z);
    const double dx = kL / 10.0, half = 0.5 * k * kL;
    const double dirichlet =
        std::sin(10.0 * k * dx / 2.0) / (10.0 * std::sin(k * dx / 2.0));  // exact for N stations
    const double sinc = std::sin(half) / half;
    EXPECT_NEAR(fz / full, std::abs(dirichlet), 1e-9) << "lambda/L = " << lambda_over_l;
    EXPECT_NEAR(fz / full, std::abs(sinc), 0.01) << "lambda/L = " << lambda_over_l;  // N = 10 vs continuum
  }
}

TEST(Strip, BeamSeasAreNotFiltered) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const double k = 2.0 * kPi / kL, omega = std::sqrt(k * kG), z = 4.0;  // a wave exactly one hull long
  const WaveField field({regular_wave(0.3, 2.0 * kPi / omega, kPi / 2.0, 0.0, kG)});  // travelling east
  const double fz = amplitude(
      [&](double t) {
        return strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), t).wrench_body(2);
      },
      omega);
  EXPECT_NEAR(fz, (kRho * kVolume - kZwdot) * 0.3 * omega * omega * std::exp(-k * z), 1e-6);
  // ... and push the hull sideways with the sway added mass, without a yaw moment.
  const double fy = amplitude(
      [&](double t) {
        return strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), t).wrench_body(1);
      },
      omega);
  EXPECT_NEAR(fy, (kRho * kVolume + 1715.4) * 0.3 * omega * omega * std::exp(-k * z), 1e-6);
  EXPECT_NEAR(strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), 0.3).wrench_body(5), 0.0, 1e-9);
  EXPECT_NEAR(strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), 0.3).wrench_body(4), 0.0, 1e-9);
}

// Sign convention: body z down, theta > 0 nose up, M_y = -sum x_i dF_z,i. When the water accelerates
// downward at the bow and upward at the stern the moment must pitch the nose down (M_y < 0), and its
// size must match the continuous strip integral -(rho A + m) a w^2 e^{-kz} int x cos(k x + chi0) dx.
TEST(Strip, PitchMomentSignAndSize) {
  const HullStations hull = uniform_hull(kL, kVolume, 40);
  const double k = 2.0 * kPi / (3.0 * kL), omega = std::sqrt(k * kG), a = 0.3, z = 3.0;
  // Phase -pi/2 at x = 0, t = 0: vertical acceleration a w^2 e^{-kz} cos(kx - pi/2) = ... sin(kx),
  // positive (down) at the bow, negative at the stern.
  const WaveField field({regular_wave(a, 2.0 * kPi / omega, 0.0, -kPi / 2.0, kG)});
  const WaveLoads loads = strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), 0.0);
  EXPECT_LT(loads.wrench_body(4), 0.0);
  EXPECT_NEAR(loads.wrench_body(2), 0.0, 1e-6);  // antisymmetric load: no net heave force
  const double per_length = (kRho * kVolume - kZwdot) / kL;
  const double half = 0.5 * kL;
  const double x_sin_integral = 2.0 * (std::sin(k * half) / (k * k) - half * std::cos(k * half) / k);
  const double expected = -per_length * a * omega * omega * std::exp(-k * z) * x_sin_integral;
  EXPECT_NEAR(loads.wrench_body(4) / expected, 1.0, 2e-3);
}

TEST(Strip, WaterRotationIsTheBriefsLeastSquaresFormula) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const double k = 2.0 * kPi / (2.5 * kL), omega = std::sqrt(k * kG);
  const WaveField field({regular_wave(0.4, 2.0 * kPi / omega, 0.0, 0.3, kG)});
  const model::Vec6 eta = pose(2.0, 1.0, 2.5);
  for (double t : {0.0, 0.4, 1.1}) {
    const WaveLoads loads = strip_wave_loads(hull, infante_strips(), field, eta, t);
    double num = 0.0, den = 0.0, mean_w = 0.0;
    for (double x : hull.x) {
      const double w = field.motion({eta(0) + x, eta(1), eta(2)}, t).velocity_ned.z();
      num += x * w;
      den += x * x;
      mean_w += w / 10.0;
    }
    EXPECT_NEAR(loads.rotation_body.y(), -num / den, 1e-12);  // q_w = -sum x_i w_i / sum x_i^2
    EXPECT_NEAR(loads.velocity_ned.z(), mean_w, 1e-12);       // the hull-averaged orbital velocity
    EXPECT_EQ(loads.wet_stations, 10);
  }
}

// For waves much longer than the hull the fitted rotation is minus the along-hull gradient of the
// vertical orbital velocity, and the mean velocity is the velocity at the CG.
TEST(Strip, LongWavesRotateTheWaterByTheirVelocityGradient) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const double k = 2.0 * kPi / (30.0 * kL), omega = std::sqrt(k * kG), a = 0.5, z = 3.0;
  const WaveField field({regular_wave(a, 2.0 * kPi / omega, 0.0, 0.0, kG)});
  for (double t : {0.0, 5.0, 11.0}) {
    const WaveLoads loads = strip_wave_loads(hull, infante_strips(), field, pose(0, 0, z), t);
    const double chi = -omega * t;
    const double dw_dx =
        -a * omega * k * std::exp(-k * z) * std::cos(chi);  // d/dx of -a w e^{-kz} sin(kx - wt)
    EXPECT_NEAR(loads.rotation_body.y(), -dw_dx, 2e-3 * a * omega * k);
    EXPECT_LT((loads.velocity_ned - field.motion({0, 0, z}, t).velocity_ned).norm(), 3e-3 * a * omega);
  }
}

TEST(Strip, PitchedHullSeesEachStationAtItsOwnDepth) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const double k = 2.0 * kPi / 20.0, omega = std::sqrt(k * kG);
  const WaveField field({regular_wave(0.3, 2.0 * kPi / omega, 0.0, 0.0, kG)});
  const double theta = 0.4, psi = 0.3;
  const model::Vec6 eta = pose(1.0, 2.0, 3.0, theta, psi);
  const model::Mat3 r = model::rotation_zyx(0.0, theta, psi);
  double fz = 0.0;
  const double dm = (kRho * kVolume - kZwdot) / 10.0;  // per station
  for (double x : hull.x) {
    const model::Vec3 p = eta.head<3>() + r * model::Vec3(x, 0.0, 0.0);
    fz += dm * (r.transpose() * field.motion(p, 0.7).acceleration_ned).z();
  }
  EXPECT_NEAR(strip_wave_loads(hull, infante_strips(), field, eta, 0.7).wrench_body(2), fz,
              1e-9 * std::abs(fz) + 1e-9);
}

TEST(Strip, DryAndDeepHullsFeelNothing) {
  const HullStations hull = uniform_hull(kL, kVolume, 10);
  const WaveField field({regular_wave(0.5, 6.0, 0.0, 0.0, kG)});
  const WaveLoads above = strip_wave_loads(hull, infante_strips(), field, pose(0, 0, -3.0), 0.0);
  EXPECT_EQ(above.wet_stations, 0);
  EXPECT_EQ(above.wrench_body, model::Vec6::Zero());
  EXPECT_EQ(above.velocity_ned, model::Vec3::Zero());
  // At the mean surface under a crest at the bow and a trough at the stern only part of the hull is wet.
  const WaveField short_wave({regular_wave(0.3, 2.0, 0.0, -kPi / 2.0, kG)});  // lambda = 6.2 m
  const WaveLoads half = strip_wave_loads(hull, infante_strips(), short_wave, pose(0, 0, 0.0), 0.0);
  EXPECT_GT(half.wet_stations, 0);
  EXPECT_LT(half.wet_stations, 10);
  // 300 m down a 6 s wave (k = 0.11) is attenuated by e^{-33}.
  const WaveLoads deep = strip_wave_loads(hull, infante_strips(), field, pose(0, 0, 300.0), 0.0);
  EXPECT_LT(deep.wrench_body.norm(), 1e-9);
}

TEST(Strip, ShapedHullDisplacesTheVolume) {
  const HullStations h = shaped_hull(kL, kVolume, {0.2, 0.6, 1.0, 1.0, 1.0, 1.0, 0.9, 0.5});
  double v = 0.0;
  for (double a : h.area) v += a * h.dx;
  EXPECT_NEAR(v, kVolume, 1e-12);
  EXPECT_NEAR(h.x.front(), -kL / 2.0 + h.dx / 2.0, 1e-12);
  EXPECT_NEAR(h.x.back(), kL / 2.0 - h.dx / 2.0, 1e-12);
  EXPECT_THROW(shaped_hull(kL, kVolume, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(uniform_hull(-1.0, kVolume, 10), std::invalid_argument);
}

}  // namespace
}  // namespace divesim::world
