// First-order Gauss-Markov process x' = -mu (x - mean) + w(t), the standard slowly varying ocean
// current model (Fossen 2021 ch. 8; docs/model.md §5), discretised exactly so that its statistics do
// not depend on the step:
//   x_{k+1} = mean + e^{-mu h} (x_k - mean) + sigma sqrt(1 - e^{-2 mu h}) N(0, 1),
// then saturated to [lower, upper]. sigma is the stationary standard deviation and 1/mu the
// correlation time: corr(x_k, x_{k+n}) = e^{-mu n h}.
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

#include "world/random.hpp"

namespace divesim::world {

struct GaussMarkovParams {
  double mean = 0.0;   // the constant part [unit of the signal]
  double sigma = 0.0;  // stationary standard deviation about the mean; 0 = constant signal
  double mu = 0.02;    // inverse correlation time [1/s]; must be > 0 when sigma > 0
  double lower = -std::numeric_limits<double>::infinity();  // saturation of the state
  double upper = std::numeric_limits<double>::infinity();
  // Starting value; NaN = start at the mean. Lets a scenario start a current away from its mean
  // and watch it relax (deterministically when sigma = 0).
  double initial = std::numeric_limits<double>::quiet_NaN();

  // Field by field, with == on each double; an `initial` not given (NaN) equals another not given.
  // No other field can be NaN: a scenario's numbers are finite (scenario/toml_reader.hpp).
  bool operator==(const GaussMarkovParams& o) const {
    const bool same_initial = initial == o.initial || (std::isnan(initial) && std::isnan(o.initial));
    return mean == o.mean && sigma == o.sigma && mu == o.mu && lower == o.lower && upper == o.upper &&
           same_initial;
  }
};

// Throws std::invalid_argument naming `what` and the offending field.
void validate(const GaussMarkovParams& p, std::string_view what);

class GaussMarkov {
 public:
  // `noise` is this process's own generator (see derive_stream).
  GaussMarkov(const GaussMarkovParams& params, Rng noise);

  const GaussMarkovParams& params() const { return params_; }
  double value() const { return x_; }
  // Expected rate of change -mu (x - mean). The sample path of a white-noise-driven process has no
  // derivative; this is its conditional mean, the part a real (band-limited) current shares.
  double drift() const;
  // Advance by h seconds (h >= 0).
  void step(double h);
  // Back to the initial value and the generator's initial state: a reset run repeats exactly.
  void reset();

 private:
  GaussMarkovParams params_;
  Rng noise_, noise_initial_;
  double x_;
};

}  // namespace divesim::world
