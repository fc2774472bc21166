#include "control/speed_hold.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace divesim::control {
namespace {

struct PiLimits {
  double k_p, k_i, band, lo, hi;
};

// One step of the PI with feed-forward that both holds run: the command feedforward + K_p e +
// K_i int(e) within [lo, hi]; the integral advances only within `band` of the set point and not
// while a limit holds the command back in the direction it would push. clamped: 1 at a limit.
double limited_pi_step(double feedforward, double error, const PiLimits& pi, double dt, double& integral,
                       double& clamped) {
  const double unclamped = feedforward + pi.k_p * error + pi.k_i * integral;
  const double command = std::clamp(unclamped, pi.lo, pi.hi);
  const bool high = unclamped > pi.hi, low = unclamped < pi.lo;
  clamped = high || low ? 1.0 : 0.0;
  const bool winds_up = (high && error > 0.0) || (low && error < 0.0);
  if (!winds_up && std::abs(error) < pi.band) integral += error * dt;
  return command;
}

}  // namespace

SpeedHold::SpeedHold() {
  params_.add("K_p", "N/(m/s)", "proportional gain on the surge-speed error", 0.0, 1e5, &K_p_);
  params_.add("K_i", "N/m", "integral gain on the surge-speed error", 0.0, 1e5, &K_i_);
  params_.add("integral_band", "m/s", "the integral runs only while |u_d - u| is below this", 0.0, 10.0,
              &band_);
  params_.add("X_uu", "kg/m", "model: quadratic surge drag for the feed-forward (negative)", -1e4, 0.0,
              &X_uu_);
  params_.add("thrust_min", "N", "smallest thrust the propellers give (negative = reverse)", -1e5, 1e5,
              &thrust_min_);
  params_.add("thrust_max", "N", "largest thrust the propellers give", -1e5, 1e5, &thrust_max_);
  signals_.add("u_error", "m/s", "surge-speed error u_d - u", &error_);
  signals_.add("u_integral", "m", "its integral", &integral_);
  signals_.add("thrust_feedforward", "N", "drag feed-forward -X_uu u_d|u_d|", &feedforward_);
  signals_.add("thrust_cmd", "N", "thrust command after the limits", &thrust_);
  signals_.add("thrust_clamped", "-", "1 while the command is at a thrust limit", &clamped_);
}

void SpeedHold::set(std::string_view name, double value) {
  const double old = params_.get(name);
  params_.set(name, value);
  if (thrust_min_ > thrust_max_) {
    params_.set(name, old);
    throw std::invalid_argument("speed_hold: thrust_min must not exceed thrust_max");
  }
}

void SpeedHold::reset() {
  integral_ = error_ = feedforward_ = thrust_ = clamped_ = 0.0;
}

double SpeedHold::update(double u_d, double u, double dt) {
  error_ = u_d - u;
  feedforward_ = -X_uu_ * u_d * std::abs(u_d);
  thrust_ = limited_pi_step(feedforward_, error_, {K_p_, K_i_, band_, thrust_min_, thrust_max_}, dt,
                            integral_, clamped_);
  return thrust_;
}

PropellerSpeedHold::PropellerSpeedHold() {
  params_.add("K_p_rpm", "rpm/(m/s)", "proportional gain on the surge-speed error (propeller in rpm)", 0.0,
              1e5, &K_p_);
  params_.add("K_i_rpm", "rpm/m", "integral gain on the surge-speed error (propeller in rpm)", 0.0, 1e5,
              &K_i_);
  params_.add("integral_band", "m/s", "the integral runs only while |u_d - u| is below this", 0.0, 10.0,
              &band_);
  params_.add("rpm_per_speed", "rpm/(m/s)", "feed-forward: steady shaft speed per m/s of surge speed", 0.0,
              1e5, &rpm_per_speed_);
  params_.add("rpm_min", "rpm", "smallest shaft-speed command (negative = reverse)", -1e5, 1e5, &rpm_min_);
  params_.add("rpm_max", "rpm", "largest shaft-speed command", -1e5, 1e5, &rpm_max_);
  signals_.add("u_error", "m/s", "surge-speed error u_d - u", &error_);
  signals_.add("u_integral", "m", "its integral", &integral_);
  signals_.add("rpm_feedforward", "rpm", "feed-forward rpm_per_speed u_d", &feedforward_);
  signals_.add("rpm_cmd", "rpm", "shaft-speed command after the limits", &rpm_);
  signals_.add("rpm_clamped", "-", "1 while the command is at an rpm limit", &clamped_);
}

void PropellerSpeedHold::set(std::string_view name, double value) {
  const double old = params_.get(name);
  params_.set(name, value);
  if (rpm_min_ > rpm_max_) {
    params_.set(name, old);
    throw std::invalid_argument("speed_hold: rpm_min must not exceed rpm_max");
  }
}

void PropellerSpeedHold::reset() {
  integral_ = error_ = feedforward_ = rpm_ = clamped_ = 0.0;
}

double PropellerSpeedHold::update(double u_d, double u, double dt) {
  error_ = u_d - u;
  feedforward_ = rpm_per_speed_ * u_d;
  rpm_ =
      limited_pi_step(feedforward_, error_, {K_p_, K_i_, band_, rpm_min_, rpm_max_}, dt, integral_, clamped_);
  return rpm_;
}

}  // namespace divesim::control
