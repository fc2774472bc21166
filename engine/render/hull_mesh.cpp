#include "render/hull_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace divesim::render {
namespace {

using Eigen::Vector3f;
constexpr float kPi = std::numbers::pi_v<float>;

const Vector3f kFinGrey{0.22F, 0.23F, 0.25F};
const Vector3f kBrass{0.78F, 0.56F, 0.24F};
const Vector3f kMastGrey{0.30F, 0.31F, 0.33F};

float signed_pow(float value, float exponent) {
  return std::copysign(std::pow(std::abs(value), exponent), value);
}

// n stations from x0 to x1, bunched toward the ends that curve: toward both (`tip_only` false) or
// toward x1 only (a nose closing to a point).
std::vector<float> stations_between(float x0, float x1, int n, bool tip_only) {
  std::vector<float> x;
  for (int i = 0; i < n; ++i) {
    const float u = static_cast<float>(i) / static_cast<float>(n - 1);
    const float s = tip_only ? std::sin(0.5F * kPi * u) : 0.5F - 0.5F * std::cos(kPi * u);
    x.push_back(x0 + (x1 - x0) * s);
  }
  return x;
}

// Grid of rings along a centre line: ring i at station x[i] (ascending), point j at angle 2*pi*j/around, a
// superellipse of half sizes (half_y, half_z) * scale(x). Normals come from the grid's own tangents so they
// are smooth, and they are turned outward from the centre line.
void add_superellipse_loft(Mesh& mesh, const Vector3f& centre, const std::vector<float>& x, int around,
                           float half_y, float half_z, float exponent, float (*scale)(float, float, float),
                           const Vector3f& color) {
  const auto first = mesh.next_index();
  const int stations = static_cast<int>(x.size());
  auto point = [&](int i, int j) {
    const float phi = 2.0F * kPi * static_cast<float>(j) / static_cast<float>(around);
    const float xi = x[static_cast<std::size_t>(i)];
    const float k = scale(xi, x.front(), x.back());
    return Vector3f(xi, centre.y() + k * half_y * signed_pow(std::cos(phi), 2.0F / exponent),
                    centre.z() + k * half_z * signed_pow(std::sin(phi), 2.0F / exponent));
  };
  for (int i = 0; i < stations; ++i) {
    for (int j = 0; j < around; ++j) {
      const Vector3f p = point(i, j);
      const Vector3f along = point(std::min(i + 1, stations - 1), j) - point(std::max(i - 1, 0), j);
      const Vector3f across = point(i, (j + 1) % around) - point(i, (j + around - 1) % around);
      Vector3f n = along.cross(across);
      const Vector3f radial(0.0F, p.y() - centre.y(), p.z() - centre.z());
      if (n.norm() < 1e-7F) {
        n = Vector3f(i == 0 ? -1.0F : 1.0F, 0.0F, 0.0F);  // a collapsed ring (the nose tip)
      } else {
        n.normalize();
        if (n.dot(radial) < 0.0F && radial.norm() > 1e-6F) n = -n;
      }
      mesh.vertices.push_back({p, n, color});
    }
  }
  auto index = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * around + (j % around)); };
  for (int i = 0; i + 1 < stations; ++i) {
    for (int j = 0; j < around; ++j) {
      mesh.add_triangle(index(i, j), index(i + 1, j + 1), index(i + 1, j));
      mesh.add_triangle(index(i, j), index(i, j + 1), index(i + 1, j + 1));
    }
  }
  // Flat caps where a ring has not closed to a point (the aft end, where the propeller boss sits), so
  // every loft is a closed surface and its back faces can be culled.
  for (const int i : {0, stations - 1}) {
    const Vector3f end = point(i, 0);
    if (std::abs(end.y() - centre.y()) < 1e-6F && std::abs(end.z() - centre.z()) < 1e-6F) continue;
    const float outward = i == 0 ? -1.0F : 1.0F;
    const auto cap_centre = mesh.next_index();
    mesh.vertices.push_back({Vector3f(end.x(), centre.y(), centre.z()), Vector3f(outward, 0, 0), color});
    const auto ring = mesh.next_index();
    for (int j = 0; j < around; ++j) mesh.vertices.push_back({point(i, j), Vector3f(outward, 0, 0), color});
    for (int j = 0; j < around; ++j) {
      const auto a = ring + static_cast<std::uint32_t>(j);
      const auto b = ring + static_cast<std::uint32_t>((j + 1) % around);
      if (i == 0) {
        mesh.add_triangle(cap_centre, b, a);
      } else {
        mesh.add_triangle(cap_centre, a, b);
      }
    }
  }
}

// Box with flat-shaded faces, given by its half sizes and a placement (rotation then translation).
void add_box(Mesh& mesh, const Vector3f& half, const Eigen::Affine3f& placement, const Vector3f& color) {
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0F, 1.0F}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = side;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const auto first = mesh.next_index();
      for (auto [a, b] : {std::pair{-1.0F, -1.0F}, {1.0F, -1.0F}, {1.0F, 1.0F}, {-1.0F, 1.0F}}) {
        Vector3f p = Vector3f::Zero();
        p[axis] = side * half[axis];
        p[u] = a * half[u];
        p[v] = b * half[v];
        mesh.vertices.push_back({placement * p, (placement.linear() * n).normalized(), color});
      }
      // (u, v, axis) is right-handed, so the corners above go counter-clockwise seen from +axis.
      if (side > 0.0F) {
        mesh.add_triangle(first, first + 1, first + 2);
        mesh.add_triangle(first, first + 2, first + 3);
      } else {
        mesh.add_triangle(first, first + 2, first + 1);
        mesh.add_triangle(first, first + 3, first + 2);
      }
    }
  }
}

void add_box(Mesh& mesh, const Vector3f& lo, const Vector3f& hi, const Vector3f& color) {
  Eigen::Affine3f placement = Eigen::Affine3f::Identity();
  placement.translate(0.5F * (lo + hi));
  add_box(mesh, 0.5F * (hi - lo), placement, color);
}

// Pod radius along x: an elliptic nose, a long parallel body and a tail tapering to 45 % for the propeller.
constexpr float kPodNose = 0.75F;  // [m]
constexpr float kPodTail = 1.25F;  // [m]
float pod_scale(float x, float x_aft, float x_fore) {
  constexpr float nose = kPodNose;
  constexpr float tail = kPodTail;
  if (x > x_fore - nose) {
    const float t = std::min(1.0F, (x - (x_fore - nose)) / nose);
    return std::sqrt(std::max(0.0F, 1.0F - t * t));
  }
  if (x < x_aft + tail) {
    const float t = (x - x_aft) / tail;
    const float smooth = t * t * (3.0F - 2.0F * t);
    return 0.45F + 0.55F * smooth;
  }
  return 1.0F;
}

float hub_scale(float x, float x_aft, float x_fore) {
  const float t = (x - x_aft) / (x_fore - x_aft);
  return 0.55F + 0.45F * std::sqrt(std::max(0.0F, t));
}

Mesh propeller(float hub_radius, float blade_radius) {
  Mesh mesh;
  add_superellipse_loft(mesh, Vector3f::Zero(), stations_between(-0.12F, 0.0F, 6, false), 12, hub_radius,
                        hub_radius, 2.0F, &hub_scale, kBrass);
  for (int blade = 0; blade < 3; ++blade) {
    const float angle = 2.0F * kPi * static_cast<float>(blade) / 3.0F;
    Eigen::Affine3f placement = Eigen::Affine3f::Identity();
    placement.translate(Vector3f(-0.06F, 0.0F, 0.0F));
    placement.rotate(Eigen::AngleAxisf(angle, Vector3f::UnitX()));
    placement.translate(Vector3f(0.0F, 0.5F * (hub_radius + blade_radius), 0.0F));
    placement.rotate(Eigen::AngleAxisf(0.5F, Vector3f::UnitY()));  // blade pitch
    add_box(mesh, Vector3f(0.012F, 0.5F * (blade_radius - hub_radius), 0.05F), placement, kBrass);
  }
  return mesh;
}

}  // namespace

Eigen::Vector3f hull_albedo() {
  return {0.95F, 0.74F, 0.06F};
}

std::vector<VehiclePart> make_infante_model(const VehicleGeometry& g) {
  const float half_length = 0.5F * g.length_m;
  const float pod_half_y = 0.235F * g.beam_m;  // two pods side by side fill the beam
  const float pod_offset_y = 0.5F * g.beam_m - pod_half_y;
  const float pod_half_z = 0.5F * g.height_m;
  const float x_aft = -half_length;
  const float x_fore = half_length;

  // Rings where the pod curves, the tail and the nose; the parallel body between needs none (each
  // triangle costs llvmpipe the same set-up whatever its size).
  std::vector<float> pod_stations = stations_between(x_aft, x_aft + kPodTail, 9, false);
  for (const float x : stations_between(x_fore - kPodNose, x_fore, 8, true)) pod_stations.push_back(x);
  std::vector<VehiclePart> parts;
  VehiclePart body;
  body.pivot = Vector3f::Zero();
  for (float side : {-1.0F, 1.0F}) {
    add_superellipse_loft(body.mesh, Vector3f(0.0F, side * pod_offset_y, 0.0F), pod_stations, 20, pod_half_y,
                          pod_half_z, 3.5F, &pod_scale, hull_albedo());
  }
  // The deck that makes the twin hull one vehicle, and the mast with the antennas.
  add_box(body.mesh, Vector3f(-0.33F * g.length_m, -pod_offset_y, -pod_half_z),
          Vector3f(0.29F * g.length_m, pod_offset_y, -0.15F * g.height_m), hull_albedo());
  add_box(body.mesh, Vector3f(0.08F * g.length_m, -0.03F, -pod_half_z - 0.28F),
          Vector3f(0.12F * g.length_m, 0.03F, -pod_half_z + 0.01F), kMastGrey);
  parts.push_back(std::move(body));

  const float hinge_x = x_aft + 0.13F * g.length_m;
  for (float side : {-1.0F, 1.0F}) {
    VehiclePart plane;
    plane.motion = PartMotion::stern_plane;
    plane.pivot = Vector3f(hinge_x, side * (pod_offset_y + 0.6F * pod_half_y), 0.0F);
    const float root = pod_offset_y + 0.55F * pod_half_y;
    const float tip = root + 0.4F;
    add_box(plane.mesh, Vector3f(hinge_x - 0.24F, side > 0 ? root : -tip, -0.018F),
            Vector3f(hinge_x + 0.09F, side > 0 ? tip : -root, 0.018F), kFinGrey);
    parts.push_back(std::move(plane));

    VehiclePart rudder;
    rudder.motion = PartMotion::rudder;
    const float rudder_x = hinge_x - 0.15F;
    rudder.pivot = Vector3f(rudder_x, side * pod_offset_y, -0.5F * pod_half_z);
    add_box(rudder.mesh, Vector3f(rudder_x - 0.22F, side * pod_offset_y - 0.018F, -pod_half_z - 0.2F),
            Vector3f(rudder_x + 0.08F, side * pod_offset_y + 0.018F, -0.45F * pod_half_z), kFinGrey);
    parts.push_back(std::move(rudder));

    VehiclePart prop;
    prop.motion = PartMotion::propeller;
    prop.spin_sign = side;
    prop.pivot = Vector3f(x_aft - 0.02F, side * pod_offset_y, 0.0F);
    prop.mesh = propeller(0.06F, 0.21F);
    for (auto& v : prop.mesh.vertices) v.position += prop.pivot;
    parts.push_back(std::move(prop));
  }
  return parts;
}

}  // namespace divesim::render
