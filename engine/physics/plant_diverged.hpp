// Thrown by Plant::step when the tick would produce a non-finite state (the model returned NaN or
// infinity). The plant keeps the last finite state, so the simulation can stop cleanly, record why
// (Telemetry::stop_reason) and still write what it has.
#pragma once

#include <stdexcept>
#include <string>

namespace divesim::physics {

class PlantDiverged : public std::runtime_error {
 public:
  explicit PlantDiverged(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace divesim::physics
