// Navigation sensors: each scalar channel reads truth + bias + sigma N(0,1) at its own sample rate and
// holds the value between samples (sample-and-hold, as a real sensor bus delivers it). Every channel
// owns a noise stream derived from the generator passed at construction, so a seed fixes all noise
// and re-tuning one channel leaves the others' noise unchanged.
//
// The accelerometer measures specific force in the body frame, as a real strap-down IMU does:
//   f_b = nu1_dot + omega x nu1 - R^T [0 0 g]^T     (reads (0, 0, -g) at rest, level; z down).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "control/controller.hpp"
#include "model/types.hpp"
#include "world/random.hpp"

namespace divesim::world {

enum class Channel : std::size_t {
  X,
  Y,
  Depth,  // NED position [m] (x, y: USBL/LBL fix; depth: pressure sensor)
  Roll,
  Pitch,
  Yaw,  // attitude [rad] (AHRS)
  U,
  V,
  W,  // body velocity [m/s] (DVL)
  P,
  Q,
  R,  // body rates [rad/s] (gyros)
  AccelX,
  AccelY,
  AccelZ,  // specific force, body frame [m/s^2]
  Count
};
inline constexpr std::size_t kChannelCount = static_cast<std::size_t>(Channel::Count);

std::string_view channel_name(Channel c);          // "x", "depth", "pitch", "accel_z", ...
Channel channel_from_name(std::string_view name);  // throws std::invalid_argument listing the names

struct ChannelParams {
  double sigma = 0.0;    // white-noise standard deviation [channel unit]
  double bias = 0.0;     // constant offset [channel unit]
  double rate_hz = 0.0;  // sample rate [Hz]; 0 = a new sample at every read
  bool operator==(const ChannelParams&) const = default;
};

struct SensorParams {
  std::array<ChannelParams, kChannelCount> channels{};
  double gravity = 9.81;  // g the accelerometer feels [m/s^2]; use the plant's

  ChannelParams& operator[](Channel c) { return channels[static_cast<std::size_t>(c)]; }
  const ChannelParams& operator[](Channel c) const { return channels[static_cast<std::size_t>(c)]; }
  bool operator==(const SensorParams&) const = default;
};

void validate(const SensorParams& p);

// The truth a sensor looks at: the plant's state and body acceleration at time t.
struct TrueMotion {
  double t = 0.0;
  model::RigidState state;
  model::Vec6 nu_dot = model::Vec6::Zero();  // Plant::last_acceleration()
  // The current's velocity in body axes. The velocity channels u, v, w measure the speed through
  // the water (a DVL in water-track mode, a speed log): nu_1 - current_body. That is the speed the
  // fins and the hull feel, the U of every controller's model (docs/model.md §5: "close the surge
  // loop on u_r"). The accelerometer still feels the motion over ground.
  model::Vec3 current_body = model::Vec3::Zero();
};

struct SensorReadings {
  double t = 0.0;
  std::array<double, kChannelCount> value{};
  std::array<bool, kChannelCount> fresh{};  // a new sample was taken at this read

  double operator[](Channel c) const { return value[static_cast<std::size_t>(c)]; }
  bool is_fresh(Channel c) const { return fresh[static_cast<std::size_t>(c)]; }
  model::Vec3 specific_force() const;
  // The readings as a controller sees them; z_dot from the kinematics with measured values,
  // z_dot = -u sin(theta) + v cos(theta) sin(phi) + w cos(theta) cos(phi).
  control::Measurement measurement() const;
};

// What each channel would read without noise or bias (velocities through the water, see TrueMotion).
std::array<double, kChannelCount> true_channel_values(const TrueMotion& truth, double gravity);

class SensorSuite {
 public:
  SensorSuite(const SensorParams& params, Rng& rng);

  const SensorParams& params() const { return params_; }
  // Read every channel at truth.t (reads must come in non-decreasing time).
  SensorReadings read(const TrueMotion& truth);
  // Back to the state right after construction: the same reads give the same noise again.
  void reset();

 private:
  struct ChannelState {
    Rng noise, noise_initial;
    double held = 0.0;
    double next_sample_t = 0.0;
    bool sampled = false;
  };
  SensorParams params_;
  std::array<ChannelState, kChannelCount> state_;
};

}  // namespace divesim::world
