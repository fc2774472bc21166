#include "world/current.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace divesim::world {

void validate(const CurrentParams& p) {
  validate(p.speed, "current.speed");
  validate(p.direction, "current.direction");
  validate(p.vertical, "current.vertical");
  for (std::size_t i = 0; i < p.profile.size(); ++i) {
    const CurrentProfilePoint& pt = p.profile[i];
    const std::string where = "current.profile[" + std::to_string(i) + "]";
    if (!std::isfinite(pt.depth) || !std::isfinite(pt.speed_factor) || !std::isfinite(pt.direction_offset))
      throw std::invalid_argument(where + ": values must be finite");
    if (pt.speed_factor < 0.0) throw std::invalid_argument(where + ": speed_factor must be >= 0");
    if (i > 0 && !(pt.depth > p.profile[i - 1].depth))
      throw std::invalid_argument(where + ": depths must be strictly increasing");
  }
}

Current::Current(const CurrentParams& params, Rng& rng)
    : params_((validate(params), params)),
      speed_(params.speed, derive_stream(rng)),
      direction_(params.direction, derive_stream(rng)),
      vertical_(params.vertical, derive_stream(rng)) {}

void Current::advance(double h) {
  speed_.step(h);
  direction_.step(h);
  vertical_.step(h);
}

void Current::reset() {
  speed_.reset();
  direction_.reset();
  vertical_.reset();
}

CurrentProfilePoint Current::profile_at(double depth) const {
  const auto& pr = params_.profile;
  if (pr.empty()) return {depth, 1.0, 0.0};
  if (depth <= pr.front().depth) return {depth, pr.front().speed_factor, pr.front().direction_offset};
  if (depth >= pr.back().depth) return {depth, pr.back().speed_factor, pr.back().direction_offset};
  std::size_t hi = 1;
  while (pr[hi].depth < depth) ++hi;
  const CurrentProfilePoint& a = pr[hi - 1];
  const CurrentProfilePoint& b = pr[hi];
  const double s = (depth - a.depth) / (b.depth - a.depth);
  return {depth, a.speed_factor + s * (b.speed_factor - a.speed_factor),
          a.direction_offset + s * (b.direction_offset - a.direction_offset)};
}

model::Vec3 Current::velocity_ned(double depth) const {
  const CurrentProfilePoint f = profile_at(depth);
  const double v = speed_.value() * f.speed_factor;
  const double beta = direction_.value() + f.direction_offset;
  return {v * std::cos(beta), v * std::sin(beta), vertical_.value()};
}

model::Vec3 Current::acceleration_ned(double depth) const {
  const CurrentProfilePoint f = profile_at(depth);
  const double v = speed_.value() * f.speed_factor;
  const double v_dot = speed_.drift() * f.speed_factor;
  const double beta = direction_.value() + f.direction_offset;
  const double beta_dot = direction_.drift();
  return {v_dot * std::cos(beta) - v * beta_dot * std::sin(beta),
          v_dot * std::sin(beta) + v * beta_dot * std::cos(beta), vertical_.drift()};
}

}  // namespace divesim::world
