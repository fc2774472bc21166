// Critically damped second-order low-pass  y/r = omega^2 / (s + omega)^2, discretised exactly for an
// input held constant over the step (zero-order hold), so its response does not depend on the
// control rate. One building block for: the MRAC reference model and MIT sensitivity filters
// (model.md §3a), the backstepping command filters (§3c) and the PID depth prefilter (§3d).
#pragma once

namespace divesim::control {

class CriticallyDampedFilter {
 public:
  explicit CriticallyDampedFilter(double omega = 1.0) : omega_(omega) {}

  void set_omega(double omega) { omega_ = omega; }
  double omega() const { return omega_; }
  void reset(double y = 0.0, double y_dot = 0.0) {
    y_ = y;
    y_dot_ = y_dot;
  }
  // Advances the state over dt with the input held at `input`.
  void step(double input, double dt);

  double y() const { return y_; }
  double y_dot() const { return y_dot_; }
  // y'' for the given (current) input: omega^2 (r - y) - 2 omega y'.
  double y_ddot(double input) const { return omega_ * omega_ * (input - y_) - 2.0 * omega_ * y_dot_; }

 private:
  double omega_;
  double y_ = 0.0, y_dot_ = 0.0;
};

}  // namespace divesim::control
