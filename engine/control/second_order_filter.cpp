#include "control/second_order_filter.hpp"

#include <cmath>

namespace divesim::control {

void CriticallyDampedFilter::step(double input, double dt) {
  // With the input held, the deviation from the equilibrium [input, 0] evolves by
  // exp(A dt), A = [[0, 1], [-w^2, -2w]] (a double eigenvalue -w):
  //   exp(A h) = e^{-w h} [[1 + w h, h], [-w^2 h, 1 - w h]].
  const double w = omega_;
  const double decay = std::exp(-w * dt);
  const double e = y_ - input;
  const double e_dot = y_dot_;
  y_ = input + decay * ((1.0 + w * dt) * e + dt * e_dot);
  y_dot_ = decay * (-w * w * dt * e + (1.0 - w * dt) * e_dot);
}

}  // namespace divesim::control
