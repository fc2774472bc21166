// The outer shape of a torpedo-shaped vehicle, as `divesim render` and the GUI draw it: a Myring hull
// profile (Myring 1976: an elliptic-power nose, a parallel middle body, a cubic tail cone), the
// cruciform fins, the propeller and an optional shroud, and the hull's colour. The vehicle file's
// [shape] table (docs/vehicle-format.md) fills it; the physics takes its geometry from
// ComponentBuildupParams and never reads this. Plain data of the standard library only, so the
// renderer can hold it without linking the model.
#pragma once

#include <array>

namespace divesim::model {

struct HullShape {
  double length = 1.6;     // overall length L [m] ([hull] length_m), nose tip to tail end
  double diameter = 0.19;  // the middle body's diameter d [m] ([hull] diameter_m)
  // Myring nose over the full length a: r = d/2 (1 - ((s - a)/a)^2)^(1/n), s from the profile's own
  // tip; nose_offset cuts the tip off there (a blunt nose: REMUS' transducer face).
  double nose_length = 0.191;
  double nose_exponent = 2.0;
  double nose_offset = 0.0165;
  // Myring tail over the full length c, closing at the semi-angle tail_angle [rad];
  // tail_offset cuts its end off (where the propeller shaft leaves the hull).
  double tail_length = 0.541;
  double tail_angle = 0.436;
  double tail_offset = 0.0368;
  // Four fins in a cross: two stern planes (port, starboard) and two rudders (top, bottom), each on a
  // hinge at body x = fin_x [m] (body origin at the hull's centre), span from the hull's surface out;
  // the chords follow from the vehicle's fin areas (one fin = half its pair's area).
  double fin_x = -0.72;
  double fin_span = 0.0857;
  double stern_chord = 0.0776;
  double rudder_chord = 0.0776;
  double propeller_diameter = 0.14;  // [m] ([propeller] diameter_m)
  int propeller_blades = 3;
  bool shroud = false;                             // a duct around the propeller
  std::array<double, 3> colour{0.95, 0.74, 0.06};  // the hull's albedo, linear RGB in [0, 1]

  bool operator==(const HullShape&) const = default;
};

}  // namespace divesim::model
