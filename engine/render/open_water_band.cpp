#include "render/open_water_band.hpp"

namespace divesim::render {

namespace {
// The band is widened by this factor on both sides: its extra rows are hidden by the depth test.
constexpr double kMargin = 1.1;
}  // namespace

std::optional<OpenWaterBand> open_water_band(const Eigen::Vector3d& eye, const OpenWaterBounds& b) {
  // Below the deepest trough (z = +lift), every upward ray meets the surface before the crests' level.
  const double below_crests = eye.z() + b.surface_lift;
  const double above_seabed = b.seabed_z - eye.z();  // > 0: every downward ray meets the seabed
  if (eye.z() <= b.surface_lift || above_seabed <= 0.0 || b.seabed_reach <= 0.0 || b.surface_reach <= 0.0 ||
      b.band_radius <= b.seabed_reach || b.band_radius <= b.surface_reach) {
    return std::nullopt;
  }
  // A ray rising at slope s (rise over horizontal run) passes the crests' level within below_crests / s
  // of the camera, so it meets the surface inside its reach once s >= below_crests / surface_reach; a
  // falling one meets the seabed inside its reach once s >= above_seabed / seabed_reach.
  return OpenWaterBand{b.band_radius, eye.z() - kMargin * b.band_radius * below_crests / b.surface_reach,
                       eye.z() + kMargin * b.band_radius * above_seabed / b.seabed_reach};
}

}  // namespace divesim::render
