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
// scale[i] multiplies the half sizes at station i.
void add_superellipse_loft(Mesh& mesh, const Vector3f& centre, const std::vector<float>& x, int around,
                           float half_y, float half_z, float exponent, const std::vector<float>& scale,
                           const Vector3f& color) {
  const auto first = mesh.next_index();
  const int stations = static_cast<int>(x.size());
  auto point = [&](int i, int j) {
    const float phi = 2.0F * kPi * static_cast<float>(j) / static_cast<float>(around);
    const float xi = x[static_cast<std::size_t>(i)];
    const float k = scale[static_cast<std::size_t>(i)];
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

// The scale of a loft at each station, from a profile of (x, first station, last station).
std::vector<float> station_scales(const std::vector<float>& x, float (*scale)(float, float, float)) {
  std::vector<float> k;
  for (const float xi : x) k.push_back(scale(xi, x.front(), x.back()));
  return k;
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

// A propeller about the x axis, its hub from x = -0.12 size to 0 and its blades at the hub's middle;
// size 1 is INFANTE's (blade chord 0.1 m, thickness 24 mm).
Mesh propeller(float hub_radius, float blade_radius, float size = 1.0F, int blades = 3,
               const Vector3f& color = kBrass) {
  Mesh mesh;
  const std::vector<float> hub = stations_between(-0.12F * size, 0.0F, 6, false);
  add_superellipse_loft(mesh, Vector3f::Zero(), hub, 12, hub_radius, hub_radius, 2.0F,
                        station_scales(hub, &hub_scale), color);
  for (int blade = 0; blade < blades; ++blade) {
    const float angle = 2.0F * kPi * static_cast<float>(blade) / static_cast<float>(blades);
    Eigen::Affine3f placement = Eigen::Affine3f::Identity();
    placement.translate(Vector3f(-0.06F * size, 0.0F, 0.0F));
    placement.rotate(Eigen::AngleAxisf(angle, Vector3f::UnitX()));
    placement.translate(Vector3f(0.0F, 0.5F * (hub_radius + blade_radius), 0.0F));
    placement.rotate(Eigen::AngleAxisf(0.5F, Vector3f::UnitY()));  // blade pitch
    add_box(mesh, Vector3f(0.012F * size, 0.5F * (blade_radius - hub_radius), 0.05F * size), placement,
            color);
  }
  return mesh;
}

// A surface of revolution about the x axis of a closed polygon in (x, r) (a duct's cross-section):
// each edge of the polygon becomes a band, flat-shaded, wound so its normal points out of the polygon's
// side of the band (the polygon runs counter-clockwise with r up).
void add_revolved_polygon(Mesh& mesh, const std::vector<Eigen::Vector2f>& polygon, int around,
                          const Vector3f& color) {
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2f p = polygon[k];
    const Eigen::Vector2f q = polygon[(k + 1) % n];
    const Eigen::Vector2f d = q - p;
    const Eigen::Vector2f out(d.y(),
                              -d.x());  // (x, r): right of the edge, outside a counter-clockwise polygon
    for (int j = 0; j < around; ++j) {
      const float phi0 = 2.0F * kPi * static_cast<float>(j) / static_cast<float>(around);
      const float phi1 = 2.0F * kPi * static_cast<float>((j + 1) % around) / static_cast<float>(around);
      auto at = [](const Eigen::Vector2f& xr, float phi) {
        return Vector3f(xr.x(), xr.y() * std::cos(phi), xr.y() * std::sin(phi));
      };
      const float mid = 2.0F * kPi * (static_cast<float>(j) + 0.5F) / static_cast<float>(around);
      const Vector3f normal =
          Vector3f(out.x(), out.y() * std::cos(mid), out.y() * std::sin(mid)).normalized();
      const auto first = mesh.next_index();
      for (const Vector3f& corner : {at(p, phi0), at(q, phi0), at(q, phi1), at(p, phi1)}) {
        mesh.vertices.push_back({corner, normal, color});
      }
      const Vector3f face = (mesh.vertices[first + 1].position - mesh.vertices[first].position)
                                .cross(mesh.vertices[first + 2].position - mesh.vertices[first].position);
      if (face.dot(normal) >= 0.0F) {
        mesh.add_triangle(first, first + 1, first + 2);
        mesh.add_triangle(first, first + 2, first + 3);
      } else {
        mesh.add_triangle(first, first + 2, first + 1);
        mesh.add_triangle(first, first + 3, first + 2);
      }
    }
  }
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
                          pod_half_z, 3.5F, station_scales(pod_stations, &pod_scale), hull_albedo());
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

float myring_radius(const model::HullShape& h, float x) {
  const double a = h.nose_length;
  const double c = h.tail_length;
  const double d = h.diameter;
  const double b = h.length - (a - h.nose_offset) - (c - h.tail_offset);  // the parallel middle body
  double s = h.nose_offset + (0.5 * h.length - static_cast<double>(x));   // from the profile's tip
  constexpr double kEnd = 1e-6;  // [m]: float body coordinates of the ends still count as on the hull
  if (s < h.nose_offset - kEnd || s > h.nose_offset + h.length + kEnd) return 0.0F;
  s = std::clamp(s, h.nose_offset, h.nose_offset + h.length);
  if (s < a) {
    const double t = (s - a) / a;
    return static_cast<float>(0.5 * d * std::pow(std::max(0.0, 1.0 - t * t), 1.0 / h.nose_exponent));
  }
  if (s <= a + b) return static_cast<float>(0.5 * d);
  const double xi = s - a - b;
  const double tan_angle = std::tan(h.tail_angle);
  const double r = 0.5 * d - (1.5 * d / (c * c) - tan_angle / c) * xi * xi +
                   (d / (c * c * c) - tan_angle / (c * c)) * xi * xi * xi;
  return static_cast<float>(std::max(0.0, r));
}

std::vector<VehiclePart> make_torpedo_model(const model::HullShape& h) {
  const float half_length = static_cast<float>(0.5 * h.length);
  const float radius = static_cast<float>(0.5 * h.diameter);
  const Vector3f colour(static_cast<float>(h.colour[0]), static_cast<float>(h.colour[1]),
                        static_cast<float>(h.colour[2]));
  const float x_aft = -half_length;
  const float x_tail = x_aft + static_cast<float>(h.tail_length - h.tail_offset);  // where the tail starts
  const float x_nose = half_length - static_cast<float>(h.nose_length - h.nose_offset);  // and the nose
  // Rings along the tail cone and bunched toward the nose tip; none along the parallel middle body.
  std::vector<float> stations = stations_between(x_aft, x_tail, 12, false);
  for (const float x : stations_between(x_nose, half_length, 10, true)) {
    if (x > stations.back()) stations.push_back(x);
  }
  // The end rings are the cut-off faces (flat caps), or a point where the profile closes.
  std::vector<float> scale;
  for (const float x : stations) scale.push_back(myring_radius(h, x) / radius);

  std::vector<VehiclePart> parts;
  VehiclePart body;
  body.pivot = Vector3f::Zero();
  add_superellipse_loft(body.mesh, Vector3f::Zero(), stations, 24, radius, radius, 2.0F, scale, colour);
  parts.push_back(std::move(body));

  // The cruciform fins: a thin plate each, hinged at a quarter of its chord, its root inside the hull
  // (the tail narrows aft, so at the trailing edge's radius it is hidden along the whole chord).
  const auto fin_x = static_cast<float>(h.fin_x);
  const auto span = static_cast<float>(h.fin_span);
  for (const bool rudder : {false, true}) {
    const auto chord = static_cast<float>(rudder ? h.rudder_chord : h.stern_chord);
    const float lead = fin_x + 0.25F * chord;
    const float trail = fin_x - 0.75F * chord;
    const float root = 0.9F * myring_radius(h, trail);
    const float hinge_radius = myring_radius(h, fin_x);
    const float half_thickness = std::max(0.06F * chord, 0.002F);  // a 12 % section
    for (const float side : {-1.0F, 1.0F}) {
      VehiclePart fin;
      fin.motion = rudder ? PartMotion::rudder : PartMotion::stern_plane;
      const float r0 = side > 0.0F ? root : -(root + span);
      const float r1 = side > 0.0F ? root + span : -root;
      if (rudder) {
        fin.pivot = Vector3f(fin_x, 0.0F, side * hinge_radius);
        add_box(fin.mesh, Vector3f(trail, -half_thickness, r0), Vector3f(lead, half_thickness, r1), kFinGrey);
      } else {
        fin.pivot = Vector3f(fin_x, side * hinge_radius, 0.0F);
        add_box(fin.mesh, Vector3f(trail, r0, -half_thickness), Vector3f(lead, r1, half_thickness), kFinGrey);
      }
      parts.push_back(std::move(fin));
    }
  }

  // The propeller on the tail's cut-off face (or just aft of its tip), scaled from INFANTE's by diameter.
  const auto blade_radius = static_cast<float>(0.5 * h.propeller_diameter);
  const float hub_radius = std::max(myring_radius(h, x_aft), 0.12F * blade_radius);
  const float size = blade_radius / 0.21F;
  VehiclePart prop;
  prop.motion = PartMotion::propeller;
  prop.pivot = Vector3f(x_aft, 0.0F, 0.0F);
  prop.mesh = propeller(hub_radius, blade_radius, size, h.propeller_blades, kFinGrey);
  for (auto& v : prop.mesh.vertices) v.position += prop.pivot;
  parts.push_back(std::move(prop));

  if (h.shroud) {
    // A duct around the blades, a little longer than the hub, its section a thick ring.
    VehiclePart shroud;
    shroud.pivot = Vector3f::Zero();
    const float inner = 1.05F * blade_radius;
    const float outer = inner + 0.08F * blade_radius;
    const float x0 = x_aft - 0.16F * size;
    const float x1 = x_aft + 0.04F * size;
    add_revolved_polygon(shroud.mesh, {{x0, outer}, {x0, inner}, {x1, inner}, {x1, outer}}, 24, kFinGrey);
    parts.push_back(std::move(shroud));
  }
  return parts;
}

std::vector<VehiclePart> make_vehicle_model(const std::optional<model::HullShape>& shape) {
  return shape ? make_torpedo_model(*shape) : make_infante_model();
}

}  // namespace divesim::render
