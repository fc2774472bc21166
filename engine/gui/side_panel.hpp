// The panel docked at the right of the window: run controls (pause, step, reset, speed), the
// references, the controller choice and its generated parameter panel, which internal signals to
// chart, disturbance switches, the camera, and saving the scenario, telemetry and video.
#pragma once

#include <string>
#include <vector>

#include "gui/live_session.hpp"
#include "gui/run_pace.hpp"
#include "gui/strip_charts.hpp"
#include "gui/ui_command.hpp"
#include "render/camera.hpp"
#include "render/imgui_layer.hpp"

namespace divesim::gui {

struct PanelState {
  // Shown
  const LiveSession* session = nullptr;
  RunPace pace;
  render::CameraMode camera = render::CameraMode::chase;
  double frames_per_second = 0.0;
  std::string status;  // the last action's outcome or error
  bool status_is_error = false;
  // Edited in place
  StripChartOptions* charts = nullptr;
  std::string* scenario_file = nullptr;
  std::string* telemetry_file = nullptr;
  std::string* video_file = nullptr;
};

// Draws the panel as a fixed window at [x, 0] of size width x height; returns what the user asked for.
std::vector<UiCommand> draw_side_panel(const PanelState& state, float x, float width, float height,
                                       const render::Fonts& fonts);

}  // namespace divesim::gui
