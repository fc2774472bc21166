#include "render/scene_renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/paths.hpp"
#include "common/units.hpp"
#include "render/gl.hpp"
#include "render/hull_mesh.hpp"
#include "render/level_grid.hpp"
#include "render/line_batch.hpp"
#include "render/mesh_buffer.hpp"
#include "render/open_water_band.hpp"
#include "render/seabed_rings.hpp"
#include "render/shader_program.hpp"
#include "render/texture.hpp"
#include "render/transforms.hpp"
#include "render/uncovered_area.hpp"

namespace divesim::render {

// A vehicle part on the GPU and how it moves. Outside the anonymous namespace because Impl, a member
// of the public class, holds them (GCC's -Wsubobject-linkage once the file is part of a unity batch).
struct DrawnVehiclePart {
  MeshBuffer buffer;
  Eigen::Vector3f pivot;
  PartMotion motion;
  float spin_sign;
};

namespace {

using Eigen::Vector3d;
using Eigen::Vector4f;

const Vector4f kTrailColour(0.60F, 0.95F, 1.00F, 0.85F);
// Reference marks in a red-magenta no lighting or fog can turn into the hull's yellow.
const Vector4f kReferenceColour(1.00F, 0.27F, 0.47F, 0.95F);
const Vector4f kRulerColour(0.92F, 0.96F, 1.00F, 0.80F);
const Vector4f kVehicleMarkColour(0.70F, 1.00F, 1.00F, 1.00F);  // the trail's colour: where the vehicle is
constexpr std::size_t kMaxTrailPoints = 2000;
constexpr double kQuadHalfSize = 400.0;  // [m]; fog hides the edges long before
// The reference sheet is local to the vehicle: it marks the depth where it matters and, being translucent,
// costs a blend per pixel it covers.
constexpr double kReferencePlaneHalfSize = 20.0;  // [m]
constexpr double kSeabedTile = 9.0;               // texture repeat [m]
// The seabed's rings reach this far from the camera, inside the far clip plane (900 m): the fog has made
// the floor the water's colour long before, so where it ends does not show.
constexpr double kSeabedRadius = 800.0;  // [m]
// Open water is drawn on a band of a cylinder this far from the camera: beyond the seabed's rings and
// the surface's reach, inside the far clip plane; its faces, 2 pi / 64 apart, stay outside the rings.
constexpr double kOpenWaterRadius = 860.0;  // [m]
constexpr int kOpenWaterSegments = 64;
// The wave grid: as far as the flat surface reaches, 96 x 96 cells spaced ~0.1 m at the vehicle,
// ~7 m at 30 m and ~12 m at 100 m (the fog's visibility is ~60 m).
constexpr int kWaveGridCells = 96;
// The level grid carrying the sheet's fade per vertex: llvmpipe sets up each triangle on the CPU (a dense
// grid costs more than the per-pixel work it saves), and the fade changes slowly enough for 8 x 8 (1.3 m
// to 9 m on the 40 m sheet): the pixels stay within 2 levels of the per-pixel terms.
constexpr int kSheetGridCells = 8;

Eigen::Matrix4f part_transform(const DrawnVehiclePart& part, const telemetry::Sample& s,
                               double propeller_angle) {
  Eigen::Affine3f hinge = Eigen::Affine3f::Identity();
  float angle = 0.0F;
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
  switch (part.motion) {
    case PartMotion::fixed:
      return Eigen::Matrix4f::Identity();
    case PartMotion::stern_plane:
      angle = static_cast<float>(s.stern);
      axis = Eigen::Vector3f::UnitY();
      break;
    case PartMotion::rudder:
      angle = static_cast<float>(s.rudder);
      axis = Eigen::Vector3f::UnitZ();
      break;
    case PartMotion::propeller:
      angle = static_cast<float>(std::fmod(propeller_angle, 2.0 * common::kPi)) * part.spin_sign;
      break;
  }
  hinge.translate(part.pivot);
  hinge.rotate(Eigen::AngleAxisf(angle, axis));
  hinge.translate(-part.pivot);
  return hinge.matrix();
}

// The vehicles to draw: the input's fleet, or its one vehicle (unpainted).
std::vector<SceneVehicle> drawn_vehicles(const SceneInput& in) {
  if (!in.fleet.empty()) return in.fleet;
  SceneVehicle one;
  one.timeline = in.timeline;
  one.now = in.now;
  one.propeller_angle = in.propeller_angle;
  return {one};
}

Vector3d drawn_position(const SceneVehicle& v) {
  return Vector3d(v.now.x, v.now.y, v.now.z) + v.offset;
}

// The pixel (top-left origin) a point projects to, when it is in front of the camera and inside the
// frame's central 98 %.
std::optional<Eigen::Vector2f> screen_pixel(const Eigen::Matrix4f& vp, const Vector3d& point, int width,
                                            int height) {
  const Eigen::Vector4f clip = vp * Eigen::Vector4f(point.cast<float>().homogeneous());
  if (clip.w() <= 0.1F) return std::nullopt;
  const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
  if (ndc.cwiseAbs().maxCoeff() > 0.98F) return std::nullopt;
  return Eigen::Vector2f((0.5F + 0.5F * ndc.x()) * static_cast<float>(width),
                         (0.5F - 0.5F * ndc.y()) * static_cast<float>(height));
}

Vector4f with_alpha(const Eigen::Vector3f& rgb, float alpha) {
  return {rgb.x(), rgb.y(), rgb.z(), alpha};
}

// Each panel's pixels get its colour and the nearest depth, so every later draw (depth test LEQUAL,
// geometry beyond the near plane) fails there before its fragment shader runs. A scissored clear is
// the cheapest fill there is: no shader, no blending.

void scissor(const PixelRect& r, int frame_height) {
  glScissor(r.x, frame_height - r.y - r.height, r.width, r.height);  // GL's rows count from the bottom
}

// Scissors draws to the frame's open areas (SceneInput::open_areas): all of them at once, or one at a time.
struct OpenAreas {
  const std::vector<PixelRect>& rects;
  int frame_height;
  PixelRect all = bounding_rect(rects);
  void scissor_to_all() const {
    if (rects.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    scissor(all, frame_height);
  }
  // Runs draw once per area (once, unscissored, without any), then scissors to all of them again.
  template <typename Draw>
  void each(Draw&& draw) const {
    if (rects.empty()) {
      draw();
      return;
    }
    for (const PixelRect& r : rects) {
      scissor(r, frame_height);
      draw();
    }
    scissor(all, frame_height);
  }
};

}  // namespace

void fill_panels(const std::vector<OpaquePanel>& panels, int frame_height) {
  if (panels.empty()) return;
  glEnable(GL_SCISSOR_TEST);
  glClearDepth(0.0);
  for (const auto& panel : panels) {
    scissor(panel.rect, frame_height);
    glClearColor(panel.colour.x(), panel.colour.y(), panel.colour.z(), 1.0F);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  glClearDepth(1.0);
  glDisable(GL_SCISSOR_TEST);
}

struct SceneRenderer::Impl {
  SceneOptions options;
  ShaderProgram lit{{"lit.vert"}, {"water.glsl", "lit.frag"}};
  ShaderProgram seabed{{"water.glsl", "seabed.vert"}, {"water.glsl", "seabed.glsl", "seabed.frag"}};
  ShaderProgram seabed_far{{"water.glsl", "seabed.vert"}, {"water.glsl", "seabed.glsl", "seabed_far.frag"}};
  ShaderProgram surface{{"water.glsl", "surface.glsl", "surface.vert"},
                        {"water.glsl", "surface.glsl", "surface.frag"}};
  std::unique_ptr<ShaderProgram> wave_shader;  // only with waves
  std::unique_ptr<WaveSurface> waves;
  double wave_lift = 0.0;  // [m]: the highest the waves' crests can rise above z = 0 (sum of amplitudes)
  ShaderProgram plane{{"water.glsl", "reference_plane.vert"}, {"reference_plane.frag"}};
  ShaderProgram background{{"water.glsl", "background.vert"}, {"water.glsl", "background.frag"}};
  ShaderProgram line{{"line.vert"}, {"water.glsl", "line.frag"}};
  Texture seabed_texture{common::data_path("assets/textures/seabed.png")};
  std::vector<DrawnVehiclePart> parts;
  LineBatch lines;
  SeabedRings seabed_rings;
  LevelGrid sheet_grid{kSheetGridCells};
  unsigned quad_vao = 0, quad_vbo = 0, empty_vao = 0;

  explicit Impl(const SceneOptions& o) : options(o) {
    if (!options.waves.empty()) {
      wave_shader = std::make_unique<ShaderProgram>(
          std::initializer_list<std::string_view>{"water.glsl", "wave_surface.vert"},
          std::initializer_list<std::string_view>{"water.glsl", "surface.glsl", "wave_surface.frag"});
      waves = std::make_unique<WaveSurface>(options.waves, kQuadHalfSize, kWaveGridCells);
      for (const auto& wave : options.waves) wave_lift += std::abs(wave.amplitude);
    }
    for (auto& part : make_vehicle_model(options.vehicle_shape)) {
      parts.push_back({MeshBuffer(part.mesh), part.pivot, part.motion, part.spin_sign});
    }
    const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenVertexArrays(1, &quad_vao);
    glGenBuffers(1, &quad_vbo);
    glBindVertexArray(quad_vao);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glGenVertexArrays(1, &empty_vao);  // core profile needs a VAO bound even for attribute-less draws
    glBindVertexArray(0);
  }
  ~Impl() {
    glDeleteBuffers(1, &quad_vbo);
    glDeleteVertexArrays(1, &quad_vao);
    glDeleteVertexArrays(1, &empty_vao);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  static void common_uniforms(const ShaderProgram& p, const Eigen::Matrix4f& vp, const Eigen::Vector3f& eye,
                              float time) {
    p.use();
    p.set("u_view_projection", vp);
    p.set("u_camera_pos", eye);
    p.set("u_time", time);
  }

  // A horizontal square of the given half size centred at `centre`: one quad, or the level grid for
  // shaders with per-vertex terms.
  static void place_level(const ShaderProgram& p, const Vector3d& centre, double half_size) {
    p.set("u_centre", Eigen::Vector3f(centre.cast<float>()));
    p.set("u_half_size", static_cast<float>(half_size));
  }
  void draw_quad(const ShaderProgram& p, const Vector3d& centre, double half_size) const {
    place_level(p, centre, half_size);
    glBindVertexArray(quad_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  static void draw_grid(const ShaderProgram& p, const LevelGrid& grid, const Vector3d& centre,
                        double half_size) {
    place_level(p, centre, half_size);
    grid.draw();
  }

  double seabed_depth(const Timeline& timeline) const {
    // A seabed further than the fog can show would never be seen: then draw a visual floor instead.
    const double visual_floor = std::max(25.0, timeline.max_depth() + 12.0);
    if (options.seabed_depth_m > 0.0 && options.seabed_depth_m <= timeline.max_depth() + 40.0) {
      return options.seabed_depth_m;
    }
    return visual_floor;
  }
};

SceneRenderer::SceneRenderer(const SceneOptions& options) : impl_(std::make_unique<Impl>(options)) {}
SceneRenderer::~SceneRenderer() = default;

std::vector<ScreenLabel> SceneRenderer::draw(const SceneInput& in) {
  Impl& m = *impl_;
  const telemetry::Sample& s = in.now;
  const std::vector<SceneVehicle> vehicles = drawn_vehicles(in);
  const bool painted = !in.fleet.empty();
  // Where the vehicles are drawn: the one vehicle's position, or the fleet's mean.
  Vector3d p(s.x, s.y, s.z);
  if (painted) {
    p = Vector3d::Zero();
    for (const auto& v : vehicles) p += drawn_position(v);
    p /= static_cast<double>(vehicles.size());
  }
  const double aspect = static_cast<double>(in.width) / static_cast<double>(in.height);
  const Eigen::Matrix4f view = look_at(in.camera.eye, in.camera.target, in.camera.up);
  const Eigen::Matrix4f projection = perspective(in.camera.fov_y, aspect, 0.1, 900.0);
  const Eigen::Matrix4f vp = projection * view;
  const Eigen::Vector3f eye = in.camera.eye.cast<float>();
  const auto time = static_cast<float>(in.animation_time_s);
  const double seabed_z = m.seabed_depth(*in.timeline);

  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glClear(GL_DEPTH_BUFFER_BIT);
  fill_panels(in.panels, in.height);
  const OpenAreas open{in.open_areas, in.height};
  open.scissor_to_all();

  // Opaque geometry front to back (the vehicle, then seabed and surface) so llvmpipe's early depth test
  // skips shading hidden pixels; open water last, only where nothing else was drawn. Shading is what a
  // frame costs on a CPU rasterizer, and x264 needs the other core.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (variant_.vehicle) {
    Impl::common_uniforms(m.lit, vp, eye, time);
    // A fleet's hulls in their paints: the paint replaces the hull's own yellow (lit.frag).
    m.lit.set("u_paint_from", hull_albedo());
    // Every part is a closed surface wound counter-clockwise seen from outside (hull_mesh.hpp): the faces
    // turned away are hidden anyway, and culling them spares llvmpipe setting up and rasterising half the
    // vehicle's triangles.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    for (const auto& v : vehicles) {
      Eigen::Matrix4f body = Eigen::Matrix4f::Identity();
      body.block<3, 3>(0, 0) = body_to_ned(v.now.roll, v.now.pitch, v.now.yaw).cast<float>();
      body.block<3, 1>(0, 3) = drawn_position(v).cast<float>();
      m.lit.set("u_paint", with_alpha(v.paint, painted ? 1.0F : 0.0F));
      for (const auto& part : m.parts) {
        m.lit.set("u_model", Eigen::Matrix4f(body * part_transform(part, v.now, v.propeller_angle)));
        part.buffer.draw();
      }
    }
    glDisable(GL_CULL_FACE);
  }

  // The seabed around the camera: the textured near part first (nearer, so it hides more of what follows
  // from the depth test), then the flat far part.
  const Vector3d seabed_centre(in.camera.eye.x(), in.camera.eye.y(), seabed_z);
  const SeabedDetail& detail = m.options.seabed_detail;
  m.seabed_rings.update(seabed_z - in.camera.eye.z(), kSeabedRadius, detail);
  const Eigen::Vector2f fade(static_cast<float>(detail.fade_start_m), static_cast<float>(detail.fade_end_m));
  const auto& mean = m.seabed_texture.mean_rgb();
  const auto seabed_uniforms = [&](const ShaderProgram& program) {
    Impl::common_uniforms(program, vp, eye, time);
    Impl::place_level(program, seabed_centre, 1.0);  // the rings' corners are in metres
    program.set("u_mean_albedo", Eigen::Vector3f(mean[0], mean[1], mean[2]));
  };
  seabed_uniforms(m.seabed);
  m.seabed.set("u_detail_fade_m", fade);
  m.seabed.set("u_tile_m", static_cast<float>(kSeabedTile));
  m.seabed.set("u_texels_per_m", static_cast<float>(m.seabed_texture.width() / kSeabedTile));
  m.seabed.set("u_focal_px", static_cast<float>(0.5 * in.height / std::tan(0.5 * in.camera.fov_y)));
  m.seabed.set("u_texture", 0);
  m.seabed_texture.bind(0);
  m.seabed_rings.draw_near();
  if (variant_.flat_far_part) seabed_uniforms(m.seabed_far);
  m.seabed_rings.draw_far();

  if (m.waves) {
    Impl::common_uniforms(*m.wave_shader, vp, eye, time);
    m.waves->draw(p.x(), p.y(), s.t);  // the sea at the sim time of the state shown; once: 18k triangles
  } else {
    Impl::common_uniforms(m.surface, vp, eye, time);
    open.each([&] { m.draw_quad(m.surface, Vector3d(p.x(), p.y(), 0.0), kQuadHalfSize); });
  }

  Impl::common_uniforms(m.background, vp, eye, time);
  m.background.set("u_inverse_view_projection", Eigen::Matrix4f(vp.inverse()));
  OpenWaterBounds bounds;
  bounds.seabed_z = seabed_z;
  bounds.seabed_reach = seabed_reach(kSeabedRadius);
  // The surface is a square around the vehicle: it covers the disc around the camera that fits inside it.
  bounds.surface_reach = kQuadHalfSize - (in.camera.eye - p).head<2>().cwiseAbs().maxCoeff();
  bounds.surface_lift = m.wave_lift;
  bounds.band_radius = kOpenWaterRadius;
  const std::optional<OpenWaterBand> band =
      variant_.open_water_band ? open_water_band(in.camera.eye, bounds) : std::nullopt;
  drew_open_water_band_ = band.has_value();
  m.background.set("u_band_segments", band ? kOpenWaterSegments : 0);
  if (band) {
    m.background.set("u_band",
                     Eigen::Vector3f(static_cast<float>(band->radius), static_cast<float>(band->top_z),
                                     static_cast<float>(band->bottom_z)));
  }
  glDepthMask(GL_FALSE);
  glBindVertexArray(m.empty_vao);
  open.each([&] {
    if (band) {
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * (kOpenWaterSegments + 1));
    } else {
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
  });
  glDepthMask(GL_TRUE);

  // Lines: trail, reference line, ruler.
  std::vector<ScreenLabel> labels;
  m.lines.clear();
  if (variant_.trail) {
    for (const auto& v : vehicles) {
      const auto& samples = v.timeline->telemetry().samples;
      const std::size_t stride = std::max<std::size_t>(1, samples.size() / kMaxTrailPoints);
      const std::size_t last = v.timeline->index_at(v.now.t);
      std::vector<Vector3d> trail;
      for (std::size_t i = 0; i <= last; i += stride)
        trail.push_back(Vector3d(samples[i].x, samples[i].y, samples[i].z) + v.offset);
      trail.push_back(drawn_position(v));
      m.lines.add_polyline(trail, painted ? with_alpha(v.paint, kTrailColour.w()) : kTrailColour, 3.0F);
    }
  }
  const Vector3d forward = (in.camera.target - in.camera.eye).normalized();
  const Vector3d right = forward.cross(in.camera.up).normalized();
  const double distance = (in.camera.target - in.camera.eye).norm();
  const bool has_reference = variant_.reference && std::isfinite(s.depth_ref);
  if (has_reference) {
    // Across the view at the reference depth through the vehicle's position: in the side view it is the
    // reference line of the thesis' plots; from other cameras a level mark below (or above) the vehicle.
    Vector3d across = right;
    across.z() = 0.0;
    if (across.norm() > 1e-6) {
      across.normalize();
      const Vector3d on_ref(p.x(), p.y(), s.depth_ref);
      m.lines.add_segment(on_ref - 60.0 * across, on_ref + 60.0 * across, kReferenceColour, 3.0F);
    }
  }
  if (variant_.ruler) {
    // A vertical ruler at the vehicle's distance, toward the left of the view, with 1 m and 5 m ticks.
    const double half_width = distance * std::tan(0.5 * in.camera.fov_y) * aspect;
    Vector3d base = in.camera.target - 0.72 * half_width * right;
    base.z() = 0.0;
    const double tick = 0.012 * distance;
    m.lines.add_segment(base, base + Vector3d(0, 0, seabed_z), kRulerColour, 2.0F);
    for (int d = 1; d <= static_cast<int>(seabed_z); ++d) {
      const bool major = d % 5 == 0;
      const Vector3d at = base + Vector3d(0, 0, d);
      m.lines.add_segment(at, at + (major ? 2.5 : 1.2) * tick * right, kRulerColour, major ? 2.0F : 1.5F);
      if (!major) continue;
      const Vector3d label_at = at + 3.0 * tick * right;
      // Past the visibility of the water the ruler has faded into the fog: so do its numbers.
      if ((label_at - in.camera.eye).norm() > 70.0) continue;
      const auto pixel = screen_pixel(vp, label_at, in.width, in.height);
      if (!pixel) continue;
      char text[16];
      std::snprintf(text, sizeof(text), "%d m", d);
      labels.push_back({*pixel, text, kRulerColour});
    }
    for (const auto& v : vehicles) {
      const Vector3d mark(base.x(), base.y(), drawn_position(v).z());
      m.lines.add_segment(mark - 2.0 * tick * right, mark + 4.0 * tick * right,
                          painted ? with_alpha(v.paint, 1.0F) : kVehicleMarkColour, 3.0F);
    }
    if (has_reference) {
      const Vector3d ref(base.x(), base.y(), s.depth_ref);
      m.lines.add_segment(ref - 2.0 * tick * right, ref + 4.0 * tick * right, kReferenceColour, 3.0F);
    }
  }
  if (painted) {
    // Each vehicle's name above it, in its paint, where it is in view.
    for (const auto& v : vehicles) {
      if (v.label.empty()) continue;
      const auto pixel = screen_pixel(vp, drawn_position(v) + Vector3d(0.0, 0.0, -1.1), in.width, in.height);
      if (pixel) labels.push_back({*pixel, v.label, with_alpha(v.paint, 1.0F)});
    }
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  Impl::common_uniforms(m.line, vp, eye, time);
  m.line.set("u_viewport", Eigen::Vector2f(static_cast<float>(in.width), static_cast<float>(in.height)));
  m.lines.draw();

  // Translucent reference plane last, without depth writes, so what is behind it still shows.
  if (has_reference) {
    glDepthMask(GL_FALSE);
    Impl::common_uniforms(m.plane, vp, eye, time);
    m.plane.set("u_colour", Vector4f(1.0F, 0.35F, 0.55F, 0.12F));
    m.draw_grid(m.plane, m.sheet_grid, Vector3d(p.x(), p.y(), s.depth_ref), kReferencePlaneHalfSize);
    glDepthMask(GL_TRUE);
  }
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  return labels;
}

}  // namespace divesim::render
