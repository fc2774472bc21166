// Linear Airy wave kinematics: the formulas of docs/model.md §5, and the physics they must satisfy
// (dispersion, incompressibility, irrotationality, the kinematic surface condition), plus the
// sea-state-3 scale check.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/units.hpp"
#include "env_test_support.hpp"
#include "world/random.hpp"
#include "world/wave_field.hpp"

namespace divesim::world {
namespace {

using test_support::kG;
using test_support::kPi;

TEST(Airy, DeepWaterDispersion) {
  const WaveComponent c = regular_wave(0.5, 8.0, 0.0, 0.0, kG);
  EXPECT_NEAR(c.omega, 2.0 * kPi / 8.0, 1e-15);
  EXPECT_NEAR(c.wavenumber, c.omega * c.omega / kG, 1e-15);
  EXPECT_NEAR(2.0 * kPi / c.wavenumber, kG * 64.0 / (2.0 * kPi), 1e-9);  // lambda = g T^2 / (2 pi) = 99.9 m
}

TEST(Airy, ElevationVelocityAndAccelerationFollowTheFormulas) {
  const double a = 0.7, beta = 0.4, phase = 0.3;
  const WaveComponent c = regular_wave(a, 6.0, beta, phase, kG);
  const WaveField field({c});
  const double w = c.omega, k = c.wavenumber;
  for (const model::Vec3& p :
       {model::Vec3(3.0, -2.0, 4.0), model::Vec3(-40.0, 17.0, 0.5), model::Vec3(0, 0, 12.0)}) {
    for (double t : {0.0, 1.3, 7.9}) {
      const double chi = k * (p.x() * std::cos(beta) + p.y() * std::sin(beta)) - w * t + phase;
      const double e = std::exp(-k * p.z());
      EXPECT_NEAR(field.elevation(p.x(), p.y(), t), a * std::cos(chi), 1e-12);
      const WaterMotion m = field.motion(p, t);
      const double uh = a * w * e * std::cos(chi);
      EXPECT_NEAR(m.velocity_ned.x(), uh * std::cos(beta), 1e-12);
      EXPECT_NEAR(m.velocity_ned.y(), uh * std::sin(beta), 1e-12);
      EXPECT_NEAR(m.velocity_ned.z(), -a * w * e * std::sin(chi), 1e-12);
      const double ah = a * w * w * e * std::sin(chi);
      EXPECT_NEAR(m.acceleration_ned.x(), ah * std::cos(beta), 1e-12);
      EXPECT_NEAR(m.acceleration_ned.y(), ah * std::sin(beta), 1e-12);
      EXPECT_NEAR(m.acceleration_ned.z(), a * w * w * e * std::cos(chi), 1e-12);
      EXPECT_NEAR(m.elevation, a * std::cos(chi), 1e-12);
    }
  }
}

TEST(Airy, AmplitudeDecaysAsExpOfMinusKz) {
  const WaveField field({regular_wave(0.5, 7.0, 0.0, 0.0, kG)});
  const double k = field.components()[0].wavenumber;
  // At x = 0, t = 0 the phase is 0, so the horizontal velocity is its full amplitude.
  const double u0 = field.motion({0, 0, 0}, 0).velocity_ned.x();
  for (double z : {1.0, 5.0, 20.0})
    EXPECT_NEAR(field.motion({0, 0, z}, 0).velocity_ned.x() / u0, std::exp(-k * z), 1e-14);
}

TEST(Airy, TheWaveTravelsInItsDirectionAtThePhaseSpeed) {
  const double beta = kPi / 3.0;
  const WaveField field({regular_wave(0.4, 9.0, beta, 1.1, kG)});
  const WaveComponent& c = field.components()[0];
  const double speed = c.omega / c.wavenumber, dt = 3.7;
  const double x = 5.0, y = -8.0;
  EXPECT_NEAR(field.elevation(x + speed * dt * std::cos(beta), y + speed * dt * std::sin(beta), dt),
              field.elevation(x, y, 0.0), 1e-12);
  // Along the crest (perpendicular to beta) nothing changes.
  EXPECT_NEAR(field.elevation(x - 30.0 * std::sin(beta), y + 30.0 * std::cos(beta), 0.0),
              field.elevation(x, y, 0.0), 1e-12);
}

// Potential flow: div v = 0 and curl v = 0; at the surface d(zeta)/dt = -w (w positive down);
// acceleration = d(velocity)/dt.
TEST(Airy, KinematicsAreIncompressibleIrrotationalAndConsistent) {
  const WaveField field({regular_wave(0.6, 5.0, 0.8, 0.2, kG), regular_wave(0.3, 11.0, -0.5, 2.0, kG)});
  const model::Vec3 p(4.0, 9.0, 3.0);
  const double t = 2.5, h = 1e-4;
  auto vel = [&](const model::Vec3& q, double tt) { return field.motion(q, tt).velocity_ned; };
  const model::Vec3 ex(h, 0, 0), ey(0, h, 0), ez(0, 0, h);
  const model::Vec3 dvdx = (vel(p + ex, t) - vel(p - ex, t)) / (2 * h);
  const model::Vec3 dvdy = (vel(p + ey, t) - vel(p - ey, t)) / (2 * h);
  const model::Vec3 dvdz = (vel(p + ez, t) - vel(p - ez, t)) / (2 * h);
  const double scale = dvdx.norm() + dvdz.norm();
  EXPECT_GT(scale, 0.05);
  EXPECT_NEAR(dvdx.x() + dvdy.y() + dvdz.z(), 0.0, 1e-7);
  EXPECT_NEAR(dvdz.x(), dvdx.z(), 1e-7);
  EXPECT_NEAR(dvdz.y(), dvdy.z(), 1e-7);
  EXPECT_NEAR(dvdx.y(), dvdy.x(), 1e-7);
  const model::Vec3 dvdt = (vel(p, t + h) - vel(p, t - h)) / (2 * h);
  EXPECT_LT((dvdt - field.motion(p, t).acceleration_ned).norm(), 1e-7);
  const double dzeta_dt =
      (field.elevation(p.x(), p.y(), t + h) - field.elevation(p.x(), p.y(), t - h)) / (2 * h);
  EXPECT_NEAR(dzeta_dt, -vel({p.x(), p.y(), 0.0}, t).z(), 1e-7);
}

TEST(Airy, AboveTheMeanLevelTheAttenuationIsHeldAtItsSurfaceValue) {
  const WaveField field({regular_wave(0.8, 6.0, 0.0, 0.0, kG)});
  EXPECT_EQ(field.motion({1.0, 0.0, -0.3}, 0.4).velocity_ned,
            field.motion({1.0, 0.0, 0.0}, 0.4).velocity_ned);
}

// docs/model.md §5: sea state 3 (H_s = 1.25 m, T_p = 7.5 s) as a regular wave of a = H_s / 2 has a
// vertical orbital amplitude of about 0.52 m/s at the surface, 0.42 m/s at 3 m and 0.26 m/s at 10 m.
TEST(Airy, SeaState3OrbitalAmplitudeScaleCheck) {
  const WaveField field({regular_wave(1.25 / 2.0, 7.5, 0.0, 0.0, kG)});
  auto vertical_amplitude = [&](double z) {
    double peak = 0.0;
    for (int i = 0; i < 750; ++i)
      peak = std::max(peak, std::abs(field.motion({0, 0, z}, 0.01 * i).velocity_ned.z()));
    return peak;
  };
  EXPECT_NEAR(vertical_amplitude(0.0), 0.52, 0.005);
  EXPECT_NEAR(vertical_amplitude(3.0), 0.42, 0.005);
  EXPECT_NEAR(vertical_amplitude(10.0), 0.26, 0.005);
}

// The along-a-line evaluation the strip model uses (phase and attenuation as geometric sequences)
// must be the point-by-point formula, also for a line that crosses the mean level (a broaching bow),
// where the held surface attenuation breaks the geometric sequence.
TEST(Airy, MotionAlongALineEqualsThePointByPointEvaluation) {
  Rng rng(7);
  const auto u = [](Rng& r) { return uniform01(r); };
  std::vector<WaveComponent> comps;
  for (int i = 0; i < 40; ++i)
    comps.push_back(regular_wave(0.05 + 0.3 * u(rng), 2.0 + 10.0 * u(rng), 6.3 * u(rng), 6.3 * u(rng), kG));
  const WaveField field(comps);
  const model::Vec3 step(0.42, 0.11, -0.06);
  for (const model::Vec3& p0 : {model::Vec3(3.0, -2.0, 4.0), model::Vec3(-20.0, 5.0, 0.2)}) {
    for (double t : {0.0, 13.7}) {
      std::vector<WaterMotion> line(10);
      field.motion_along(p0, step, t, line);
      for (std::size_t j = 0; j < line.size(); ++j) {
        const WaterMotion m = field.motion(p0 + static_cast<double>(j) * step, t);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(line[j].velocity_ned(k), m.velocity_ned(k), 1e-12) << "point " << j;
          EXPECT_NEAR(line[j].acceleration_ned(k), m.acceleration_ned(k), 1e-12) << "point " << j;
        }
        EXPECT_NEAR(line[j].elevation, m.elevation, 1e-12) << "point " << j;
      }
    }
  }
}

}  // namespace
}  // namespace divesim::world
