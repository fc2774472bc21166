// The vehicles the renderer draws, generated in code (no mesh file to keep in sync):
// * INFANTE (coefficient-table vehicles): the project's own INFANTE-like vehicle, a box-like twin hull
//   about 4.5 x 1.1 x 0.6 m joined by a deck, two stern planes and two rudders on hinges, and two
//   three-bladed propellers;
// * a torpedo (build-up vehicles, REMUS 100): the vehicle file's [shape], a Myring hull of its length
//   and diameter, four fins in a cross, a propeller on the tail and an optional duct.
// Parts are separate meshes so the renderer can turn each about its own hinge.
// Each model stays under 5k triangles because llvmpipe sets up every triangle on the CPU (platform.md
// §4). Every part is made of closed surfaces whose triangles turn counter-clockwise seen from outside
// ((b - a) x (c - a) points out, body axes being right-handed), so the renderer culls back faces.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/hull_shape.hpp"
#include "render/mesh.hpp"

namespace divesim::render {

enum class PartMotion {
  fixed,        // the hull body
  stern_plane,  // turns about +y by the applied stern angle (positive: trailing edge down -> dive)
  rudder,     // turns about +z by the applied rudder angle (positive: trailing edge to port -> turn to port)
  propeller,  // spins about +x with the propeller phase
};

struct VehiclePart {
  Mesh mesh;              // in body axes, metres
  Eigen::Vector3f pivot;  // hinge or shaft point in body axes [m]
  PartMotion motion = PartMotion::fixed;
  float spin_sign = 1.0F;  // propellers counter-rotate so the roll torque cancels
};

struct VehicleGeometry {
  float length_m = 4.5F;
  float beam_m = 1.1F;
  float height_m = 0.6F;
};

// Colours the tests look for: the hull body's albedo is this saturated yellow (the colour of the real
// vehicle's fairing), distinct from every water, seabed and HUD colour.
Eigen::Vector3f hull_albedo();

std::vector<VehiclePart> make_infante_model(const VehicleGeometry& geometry = {});

// The hull's radius [m] at body x [m] (origin at the hull's centre, x forward) of the Myring profile
// (model/hull_shape.hpp); 0 outside the hull.
float myring_radius(const model::HullShape& shape, float x);

// A torpedo-shaped vehicle from its shape: the body (fixed), stern planes on +-y and rudders on +-z
// (two of each), the propeller, and the duct when shape.shroud.
std::vector<VehiclePart> make_torpedo_model(const model::HullShape& shape);

// The vehicle's model: its shape's torpedo, or INFANTE without one.
std::vector<VehiclePart> make_vehicle_model(const std::optional<model::HullShape>& shape);

}  // namespace divesim::render
