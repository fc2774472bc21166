// Ocean current (docs/model.md §5): a horizontal speed V_c and direction beta_c, each a constant plus
// a first-order Gauss-Markov variation, an optional vertical component w_c, and an optional depth
// profile that scales the speed and turns the direction piecewise-linearly with depth:
//   current_ned(z) = ( V_c f(z) cos(beta_c + d(z)),  V_c f(z) sin(beta_c + d(z)),  w_c ).
// beta_c is the direction the water flows toward, from north, positive toward east (NED heading).
#pragma once

#include <limits>
#include <vector>

#include "model/types.hpp"
#include "world/gauss_markov.hpp"

namespace divesim::world {

struct CurrentProfilePoint {
  double depth = 0.0;             // [m], NED z
  double speed_factor = 1.0;      // f(z): multiplies V_c [-], >= 0
  double direction_offset = 0.0;  // d(z): added to beta_c [rad]
  bool operator==(const CurrentProfilePoint&) const = default;
};

struct CurrentParams {
  // V_c [m/s]; saturated at 0 from below unless told otherwise.
  GaussMarkovParams speed{.mean = 0.0,
                          .sigma = 0.0,
                          .mu = 0.02,
                          .lower = 0.0,
                          .upper = std::numeric_limits<double>::infinity(),
                          .initial = std::numeric_limits<double>::quiet_NaN()};
  GaussMarkovParams direction;  // beta_c [rad]
  GaussMarkovParams vertical;   // w_c [m/s], positive down
  // Strictly increasing depths; between points linear, beyond the ends held at the end values.
  // Empty = the same current at every depth.
  std::vector<CurrentProfilePoint> profile;
  bool operator==(const CurrentParams&) const = default;
};

// Throws std::invalid_argument with the offending field.
void validate(const CurrentParams& p);

class Current {
 public:
  // Draws one independent noise stream per process from `rng`.
  Current(const CurrentParams& params, Rng& rng);

  void advance(double h);
  void reset();

  double speed() const { return speed_.value(); }          // V_c [m/s] before the profile
  double direction() const { return direction_.value(); }  // beta_c [rad] before the profile
  double vertical() const { return vertical_.value(); }    // w_c [m/s]

  model::Vec3 velocity_ned(double depth) const;
  // Time derivative at a fixed depth from the processes' drift (see GaussMarkov::drift); this is what
  // the added-mass inertia of the current sees (model::Flow::current_accel_ned).
  model::Vec3 acceleration_ned(double depth) const;

  // The profile's (f(z), d(z)) at this depth; (1, 0) without a profile.
  CurrentProfilePoint profile_at(double depth) const;

 private:
  CurrentParams params_;
  GaussMarkov speed_, direction_, vertical_;
};

}  // namespace divesim::world
