#include "world/gauss_markov.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace divesim::world {

namespace {
double start_value(const GaussMarkovParams& p) {
  const double x0 = std::isnan(p.initial) ? p.mean : p.initial;
  return std::clamp(x0, p.lower, p.upper);
}
}  // namespace

void validate(const GaussMarkovParams& p, std::string_view what) {
  const std::string name(what);
  if (!std::isfinite(p.mean)) throw std::invalid_argument(name + ": mean must be finite");
  if (!(p.sigma >= 0.0) || !std::isfinite(p.sigma))
    throw std::invalid_argument(name + ": sigma must be finite and >= 0, got " + std::to_string(p.sigma));
  if (p.sigma > 0.0 && !(p.mu > 0.0 && std::isfinite(p.mu)))
    throw std::invalid_argument(name + ": mu (1/correlation time) must be > 0 when sigma > 0, got " +
                                std::to_string(p.mu));
  if (!(p.lower <= p.upper)) throw std::invalid_argument(name + ": lower bound must not exceed upper bound");
  if (!std::isnan(p.initial) && !std::isfinite(p.initial))
    throw std::invalid_argument(name + ": initial must be finite (or NaN for the mean)");
}

GaussMarkov::GaussMarkov(const GaussMarkovParams& params, Rng noise)
    : params_(params), noise_(noise), noise_initial_(noise), x_(0.0) {
  validate(params_, "Gauss-Markov process");
  x_ = start_value(params_);
}

double GaussMarkov::drift() const {
  return -params_.mu * (x_ - params_.mean);
}

void GaussMarkov::step(double h) {
  if (!(h >= 0.0)) throw std::invalid_argument("GaussMarkov::step: h must be >= 0");
  const double a = std::exp(-params_.mu * h);
  double next = params_.mean + a * (x_ - params_.mean);
  if (params_.sigma > 0.0) {
    // -expm1(-2 mu h) = 1 - e^{-2 mu h} without cancellation for small steps.
    next += params_.sigma * std::sqrt(-std::expm1(-2.0 * params_.mu * h)) * standard_normal(noise_);
  }
  x_ = std::clamp(next, params_.lower, params_.upper);
}

void GaussMarkov::reset() {
  noise_ = noise_initial_;
  x_ = start_value(params_);
}

}  // namespace divesim::world
