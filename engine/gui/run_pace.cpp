#include "gui/run_pace.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace divesim::gui {

RunPace RunPace::parse(const std::string& text) {
  RunPace pace;
  if (text == "realtime") return pace;
  if (text == "max") {
    pace.as_fast_as_possible = true;
    return pace;
  }
  std::size_t used = 0;
  double factor = 0.0;
  try {
    factor = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(factor > 0.0 && factor <= 10000.0)) {
    throw std::invalid_argument("speed: expected realtime, max or a factor in (0, 10000], got '" + text +
                                "'");
  }
  pace.factor = factor;
  return pace;
}

std::string RunPace::label() const {
  if (as_fast_as_possible) return "as fast as possible";
  if (factor == 1.0) return "real time";
  char text[32];
  std::snprintf(text, sizeof(text), "%gx real time", factor);
  return text;
}

double RunPace::sim_seconds_for(double wall_dt) const {
  return factor * std::clamp(wall_dt, 0.0, 0.1);
}

double PaceClock::target(double sim_time, double wall_dt, const RunPace& pace) {
  if (restart_ || sim_time != frame_end_) target_ = sim_time;
  restart_ = false;
  target_ += pace.sim_seconds_for(wall_dt);
  return target_;
}

void PaceClock::frame_ended(double sim_time, bool behind) {
  frame_end_ = sim_time;
  if (behind) target_ = sim_time;
}

}  // namespace divesim::gui
