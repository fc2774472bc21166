// The torpedo model of a build-up vehicle (render/hull_mesh.hpp, make_torpedo_model) drawn from its
// vehicle file's [shape]: closed parts wound outward (what back-face culling needs), the body as long
// and as wide as the file says with the Myring profile's volume, the fins and propeller in place, and
// the frame drawing it in the hull's colour. A bad [shape] key: RemusVehicleFileErrors
// (tests/scenario/test_remus_scenarios.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "common/paths.hpp"
#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "mesh_checks.hpp"
#include "render/framebuffer.hpp"
#include "render/hull_mesh.hpp"
#include "render/image_file.hpp"
#include "render/scene_renderer.hpp"
#include "render/timeline.hpp"
#include "render_hooks.hpp"
#include "scenario/vehicle_file.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

scenario::VehicleDescription remus() {
  return scenario::load_vehicle_file(common::data_path("assets/vehicles/remus100.toml"));
}

Eigen::AlignedBox3f bounds(const Mesh& mesh) {
  Eigen::AlignedBox3f box;
  for (const auto& v : mesh.vertices) box.extend(v.position);
  return box;
}

TEST(TorpedoModel, TheVehicleFileDescribesRemusAsAMyringHullWithItsFinsAndPropeller) {
  const auto d = remus();
  ASSERT_TRUE(d.shape.has_value());
  const model::HullShape& h = *d.shape;
  EXPECT_EQ(h.length, d.buildup->length);
  EXPECT_EQ(h.diameter, d.buildup->diameter);
  EXPECT_EQ(h.propeller_diameter, d.buildup->propeller.diameter);
  EXPECT_NEAR(h.stern_chord, 0.5 * d.buildup->stern.area / h.fin_span, 1e-12);  // one fin of the pair
  EXPECT_NEAR(h.nose_length, 0.191, 1e-12);
  EXPECT_NEAR(h.tail_angle, 25.0 * std::numbers::pi / 180.0, 1e-12);
  // The profile: full diameter along the middle body, blunt faces at both cut-off ends.
  EXPECT_FLOAT_EQ(myring_radius(h, 0.0F), 0.095F);
  EXPECT_NEAR(myring_radius(h, 0.8F), 0.0386F, 5e-4F);   // the nose face (a_offset)
  EXPECT_NEAR(myring_radius(h, -0.8F), 0.0162F, 5e-4F);  // where the shaft leaves the tail
  EXPECT_EQ(myring_radius(h, 0.81F), 0.0F);
}

TEST(TorpedoModel, EveryPartIsClosedAndWoundOutwardWithAndWithoutADuct) {
  model::HullShape shape = *remus().shape;
  for (const bool shroud : {false, true}) {
    shape.shroud = shroud;
    const auto parts = make_torpedo_model(shape);
    EXPECT_EQ(parts.size(), shroud ? 7U : 6U);
    for (const auto& part : parts) {
      const testing::MeshCheck check = testing::check_mesh(part.mesh);
      const std::string what = "shroud " + std::to_string(shroud) + ", part with motion " +
                               std::to_string(static_cast<int>(part.motion));
      EXPECT_GT(check.proper_triangles, 0U) << what;
      EXPECT_EQ(check.wound_outward, check.proper_triangles) << what;
      EXPECT_EQ(check.open_edges, 0U) << what;
      EXPECT_GT(check.volume, 0.0) << what;  // outward winding encloses a positive volume
    }
  }
}

TEST(TorpedoModel, TheBodyIsAsLongAndAsWideAsTheFileSaysWithTheProfilesVolume) {
  const model::HullShape shape = *remus().shape;
  const auto parts = make_torpedo_model(shape);
  std::size_t triangles = 0;
  int planes = 0, rudders = 0, propellers = 0;
  for (const auto& part : parts) {
    triangles += part.mesh.triangle_count();
    planes += part.motion == PartMotion::stern_plane;
    rudders += part.motion == PartMotion::rudder;
    propellers += part.motion == PartMotion::propeller;
  }
  EXPECT_LE(triangles, 5000U);  // llvmpipe sets up every triangle on the CPU
  EXPECT_EQ(planes, 2);
  EXPECT_EQ(rudders, 2);
  EXPECT_EQ(propellers, 1);

  const Mesh& body = parts.front().mesh;
  ASSERT_EQ(parts.front().motion, PartMotion::fixed);
  const Eigen::AlignedBox3f box = bounds(body);
  EXPECT_NEAR(box.min().x(), -0.8F, 1e-6F);  // L = 1.6 m about the hull's centre
  EXPECT_NEAR(box.max().x(), 0.8F, 1e-6F);
  EXPECT_NEAR(box.sizes().y(), 0.19F, 1e-6F);  // D = 0.19 m across (a ring point lies on each axis)
  EXPECT_NEAR(box.sizes().z(), 0.19F, 1e-6F);
  // Every body vertex on the profile's circle at its station, its normal pointing away from the axis.
  for (const auto& v : body.vertices) {
    const float r = std::hypot(v.position.y(), v.position.z());
    if (r < 1e-6F) continue;  // a cap's centre
    ASSERT_LE(r, myring_radius(shape, v.position.x()) + 2e-4F) << "x = " << v.position.x();
    if (std::abs(v.normal.x()) < 0.99F) {
      EXPECT_GT(v.normal.y() * v.position.y() + v.normal.z() * v.position.z(), 0.0F);
    }
  }
  // Its volume is the profile's integral of pi r^2 (times the 24-gon's area ratio), within 1 %.
  double profile = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = -0.8 + 1.6 * (i + 0.5) / n;
    const auto r = static_cast<double>(myring_radius(shape, static_cast<float>(x)));
    profile += std::numbers::pi * r * r * 1.6 / n;
  }
  const double polygon = 24.0 * std::sin(2.0 * std::numbers::pi / 24.0) / (2.0 * std::numbers::pi);
  EXPECT_NEAR(testing::check_mesh(body).volume / (profile * polygon), 1.0, 0.01);
}

TEST(TorpedoModel, FinsSitOnTheTailAtTheirHingesAndThePropellerAftOfIt) {
  const model::HullShape shape = *remus().shape;
  for (const auto& part : make_torpedo_model(shape)) {
    const Eigen::AlignedBox3f box = bounds(part.mesh);
    if (part.motion == PartMotion::stern_plane || part.motion == PartMotion::rudder) {
      EXPECT_FLOAT_EQ(part.pivot.x(), static_cast<float>(shape.fin_x));
      EXPECT_NEAR(box.sizes().x(), shape.stern_chord, 1e-5);
      const int across = part.motion == PartMotion::stern_plane ? 1 : 2;  // y for planes, z for rudders
      const float root = std::min(std::abs(box.min()[across]), std::abs(box.max()[across]));
      EXPECT_LT(root, myring_radius(shape, box.min().x()));  // the root inside the hull along the chord
      EXPECT_NEAR(box.sizes()[across], shape.fin_span, 1e-5);
    }
    if (part.motion == PartMotion::propeller) {
      float tip = 0.0F;
      for (const auto& v : part.mesh.vertices)
        tip = std::max(tip, std::hypot(v.position.y(), v.position.z()));
      EXPECT_NEAR(tip, 0.5 * shape.propeller_diameter, 0.005);  // the blade tips' corners
      EXPECT_LE(box.max().x(), -0.8F + 1e-6F);                  // behind the tail's end
    }
  }
}

// The scene draws the file's torpedo, not INFANTE: seen level from 2.4 m abeam, a level body in the
// hull's colour that covers far less of the view than INFANTE's 4.5 m twin hull does.
TEST(TorpedoModel, TheSceneDrawsTheTorpedoInTheFilesColour) {
  testing::ensure_gl();
  const auto telemetry = testing::synthetic_dive();
  const Timeline timeline(telemetry);
  const int w = 640, h = 360;
  SceneInput in;
  in.timeline = &timeline;
  in.now = timeline.at(110.0);  // nearly level
  in.now.pitch = 0.0;
  in.now.roll = 0.0;
  const Eigen::Vector3d p(in.now.x, in.now.y, in.now.z);
  const Eigen::Vector3d beside(-std::sin(in.now.yaw), std::cos(in.now.yaw), 0.0);
  in.camera = {p - 2.4 * beside, p, Eigen::Vector3d(0, 0, -1), 0.7};
  in.width = w;
  in.height = h;
  const auto draw = [&](const std::optional<model::HullShape>& shape, const char* artifact) {
    SceneOptions options;
    options.vehicle_shape = shape;
    SceneRenderer scene(options);
    Framebuffer target(w, h, 0);
    target.bind_for_drawing();
    scene.draw(in);
    testing::Image image{w, h, {}};
    target.read_rgb(image.rgb);
    write_png(testing::artifact_dir() / artifact, w, h, image.rgb);
    return image;
  };
  const testing::Image torpedo = draw(remus().shape, "torpedo_close_up.png");
  const testing::Image infante = draw(std::nullopt, "infante_close_up.png");
  const auto t = testing::hull_shape(torpedo);
  const auto i = testing::hull_shape(infante);
  EXPECT_GT(t.pixels, 5000U);
  EXPECT_NEAR(t.axis_angle_deg, 0.0, 2.0);
  EXPECT_GT(i.pixels, 2U * t.pixels) << "INFANTE, 4.5 m, fills far more of the same view";
  EXPECT_GT(testing::differing_pixels(torpedo, infante, 0, 0, w, h), 5000U);
}

}  // namespace
}  // namespace divesim::render
