// The closed loop's reference as a function of time, from the scenario's [reference]: depth steps
// and ramps (with their rate, so controllers get a consistent dz_d/dt), pitch steps for pitch-loop
// controllers, and the surge-speed reference. Pure and stateless: at(t) for any t.
#pragma once

#include <vector>

#include "control/controller.hpp"
#include "model/types.hpp"
#include "scenario/scenario.hpp"

namespace divesim::sim {

class ReferenceProfile {
 public:
  // Before the first depth (pitch) point the reference is the initial depth (pitch); without a
  // speed the initial surge speed is held.
  ReferenceProfile(const scenario::ReferenceConfig& config, const model::RigidState& initial);

  control::Reference at(double t) const;

 private:
  struct Segment {
    double t;     // start [s]
    double from;  // value at t [m]
    double to;    // target [m]
    double rate;  // [m/s]; 0 = step
  };
  std::vector<Segment> depth_;
  std::vector<scenario::PitchPoint> pitch_;
  double initial_depth_, initial_pitch_, speed_;
};

}  // namespace divesim::sim
