#include "gui/gui_app.hpp"

#include <GLFW/glfw3.h>  // GLFW_INCLUDE_NONE comes from the build: glad provides GL
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "common/units.hpp"
#include "gui/gui_script.hpp"
#include "gui/live_session.hpp"
#include "gui/panel_picture.hpp"
#include "gui/run_pace.hpp"
#include "gui/session_scene.hpp"
#include "gui/side_panel.hpp"
#include "gui/strip_chart_view.hpp"
#include "gui/view_camera.hpp"
#include "gui/window_input.hpp"
#include "render/dive_video.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/gl_loader.hpp"
#include "render/glfw_context.hpp"
#include "render/image_file.hpp"
#include "render/imgui_layer.hpp"
#include "render/scene_renderer.hpp"
#include "render/timeline.hpp"

namespace divesim::gui {
namespace {

constexpr float kPanelWidth = 380.0F;    // [px] the side panel
constexpr float kChartsHeight = 270.0F;  // [px] the strip charts under the 3D view
constexpr double kStepBudget_s = 0.012;  // wall time a frame may spend stepping when running flat out

double seconds() {
  return glfwGetTime();
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The window's back buffer as top-down RGB rows.
std::vector<std::uint8_t> read_window(int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rgb;
  render::read_rgb_top_down(width, height, rgb);
  return rgb;
}

std::unique_ptr<render::GlfwContext> open_window(const GuiOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    throw NoDisplayError(
        "no display (DISPLAY is not set): the GUI needs a window. Use `divesim render SCENARIO -o DIR` "
        "for an offscreen video and figures, or run under `xvfb-run -a -s \"-screen 0 1280x720x24\"`.");
  }
  try {
    return std::make_unique<render::GlfwContext>(options.width, options.height, "DiveSim", !options.hidden);
  } catch (const std::runtime_error& e) {
    throw NoDisplayError(std::string("cannot open a window: ") + e.what() +
                         ". Use `divesim render SCENARIO -o DIR` for an offscreen video and figures.");
  }
}

// The ImGui context of the panels, separate from the HUD's: ImGuiLayer leaves a new context current
// when none was before, which is how its IO is reached for the window's input.
ImGuiContext* context_of(const render::ImGuiLayer&, ImGuiContext* before) {
  ImGuiContext* now = ImGui::GetCurrentContext();
  if (now == before) throw std::logic_error("the GUI's ImGui context is not current after its creation");
  return now;
}

class GuiApp {
 public:
  GuiApp(const scenario::Scenario& scenario, const GuiOptions& options)
      : options_(options),
        window_(open_window(options)),
        gl_(render::load_gl(*window_)),
        ui_(create_layer()),
        ui_context_(context_of(*ui_, nullptr)),
        input_(window_->window()),
        session_(scenario),
        scene_options_(scene_options_for(session_)),
        scene_(std::make_unique<render::SceneRenderer>(scene_options_)),
        scene_run_(session_.run_number()),
        pace_(RunPace::parse(options.speed)) {
    if (options.script) script_.emplace(load_script(*options.script));
    const auto mode = render::parse_camera_mode(options.camera);
    if (!mode)
      throw std::invalid_argument("camera: expected chase, side, orbit or fixed, got '" + options.camera +
                                  "'");
    camera_.mode = *mode;
    camera_.tripod = render::tripod_for(session_.simulation().current());
    scenario_file_ = session_.scenario().name + "_tuned.toml";
    telemetry_file_ = session_.scenario().name + "_session.csv";
    video_file_ = session_.scenario().name + "_session.mp4";
    for (std::size_t i = 0;
         i < std::min<std::size_t>(2, session_.simulation().telemetry().signal_names.size()); ++i)
      charts_.signals.push_back(i);
  }

  GuiResult run() {
    GuiResult result;
    result.gl_renderer = gl_.renderer;
    double last = seconds();
    double first_frame = 0.0, first_frame_cpu = 0.0;
    while (!quit_ && !window_->should_close()) {
      glfwPollEvents();
      const double now = seconds();
      const double wall_dt = now - last;
      last = now;
      if (result.frames == 1) {  // the first frame pays for shader and texture set-up
        first_frame = now;
        first_frame_cpu = process_cpu_seconds();
      }
      advance(wall_dt);
      draw_frame(static_cast<float>(std::clamp(wall_dt, 1e-3, 0.1)));
      after_frame();
      window_->present();
      ++result.frames;
      ++frames_drawn_;
      measure_fps(now);
    }
    if (script_error_) throw ScriptError(*script_error_);
    result.wall_s = seconds() - first_frame;
    result.cpu_s = process_cpu_seconds() - first_frame_cpu;
    result.frames_per_second =
        result.frames > 1 ? static_cast<double>(result.frames - 1) / result.wall_s : 0.0;
    return result;
  }

 private:
  static std::unique_ptr<render::ImGuiLayer> create_layer() {
    ImGui::SetCurrentContext(nullptr);
    return std::make_unique<render::ImGuiLayer>(15.0F);
  }

  // A new run may bring another sea: the scene is built again only when its waves or seabed differ.
  void follow_the_run() {
    if (session_.run_number() == scene_run_) return;
    scene_run_ = session_.run_number();
    render::SceneOptions now = scene_options_for(session_);
    if (same_surroundings(now, scene_options_)) return;
    scene_options_ = std::move(now);
    scene_ = std::make_unique<render::SceneRenderer>(scene_options_);
  }

  // --- simulation and script ---------------------------------------------------------------------------
  bool advancing() const { return !pace_.paused && session_.running() && !input_.injecting(); }

  // Steps the simulation by this frame's share, running script actions at their sim times in between.
  void advance(double wall_dt) {
    const double started = seconds();
    const double tick = session_.scenario().control_period();
    const double target = pace_.as_fast_as_possible ? 0.0 : clock_.target(session_.time(), wall_dt, pace_);
    bool behind = false;
    while (!quit_) {
      if (!run_due_actions()) break;  // an action needs this frame drawn first
      if (!advancing()) break;
      const double spent = seconds() - started;
      if (pace_.as_fast_as_possible) {
        if (spent > kStepBudget_s) break;
      } else {
        if (!PaceClock::tick_due(session_.time(), tick, target)) break;
        if (spent > 2 * kStepBudget_s) {
          behind = true;
          break;
        }
      }
      session_.step();
    }
    clock_.frame_ended(session_.time(), behind || pace_.as_fast_as_possible);
  }

  // Runs every due action; false when one must wait for the frame (a screenshot, an injected click).
  bool run_due_actions() {
    if (!script_) return true;
    if (input_.injecting()) return false;  // a click's effect comes first: later actions may depend on it
    while (const ScriptAction* a = script_->due(session_.time(), advancing())) {
      // A click needs the panels laid out by an earlier frame (ImGui hovers what it drew last frame).
      if (a->verb == Verb::click && frames_drawn_ < 2) return false;
      if (a->verb == Verb::screenshot) {
        pending_screenshot_ = script_->script().resolve(a->args[0]);
        script_->pop();
        return false;
      }
      const ScriptAction action = *a;
      script_->pop();
      try {
        execute({action.verb, action.args}, &script_->script());
      } catch (const std::exception& e) {
        script_error_ = "script line " + std::to_string(action.line) + ": " + e.what();
        quit_ = true;
        return false;
      }
      if (action.verb == Verb::click || quit_) return false;
    }
    return true;
  }

  // A panel request or a script action. Throws on a refused edit or a failed write.
  void execute(const UiCommand& c, const Script* script) {
    auto file = [&](std::size_t i) {
      return script ? script->resolve(c.args[i]) : std::filesystem::path(c.args[i]);
    };
    auto number = [&](std::size_t i) { return std::stod(c.args[i]); };
    switch (c.verb) {
      case Verb::set: {
        const std::string& name = c.args[0];
        if (name == "reference.depth")
          session_.set_depth_reference(number(1));
        else if (name == "reference.speed")
          session_.set_speed_reference(number(1));
        else if (name == "reference.pitch_deg")
          session_.set_pitch_reference(common::deg_to_rad(number(1)));
        else
          session_.set_parameter(name, number(1));
        report(name + " = " + c.args[1] + " at t = " + number_text(session_.time()) + " s");
        break;
      }
      case Verb::controller:
        session_.choose_controller(c.args[0]);
        charts_.signals.clear();
        report("controller " + c.args[0] + " (run restarted)");
        break;
      case Verb::pause:
        pace_.paused = true;
        break;
      case Verb::resume:
        pace_.paused = false;
        break;
      case Verb::step: {
        const long n = c.args.empty() ? 1 : std::stol(c.args[0]);
        for (long i = 0; i < n && session_.running(); ++i) session_.step();
        break;
      }
      case Verb::reset:
        session_.reset();
        camera_.tripod = render::tripod_for(session_.simulation().current());
        report("reset: the run restarts from the scenario as edited");
        break;
      case Verb::speed: {
        const bool paused = pace_.paused;
        pace_ = RunPace::parse(c.args[0]);
        pace_.paused = paused;
        clock_.restart();
        break;
      }
      case Verb::camera:
        camera_.mode = *render::parse_camera_mode(c.args[0]);
        view_.clear();
        break;
      case Verb::orbit:
        view_.yaw += common::deg_to_rad(number(0)), view_.pitch += common::deg_to_rad(number(1));
        break;
      case Verb::zoom:
        view_.zoom *= number(0);
        break;
      case Verb::environment:
        session_.set_environment(c.args[0] == "on");
        break;
      case Verb::sensors:
        session_.set_sensors(c.args[0] == "on");
        break;
      case Verb::click:
        input_.inject_click(static_cast<float>(number(0)), static_cast<float>(number(1)));
        break;
      case Verb::screenshot:
        pending_screenshot_ = file(0);
        break;
      case Verb::save:
        session_.save_scenario(file(0));
        report("saved " + file(0).string());
        break;
      case Verb::record:
        session_.save_telemetry(file(0));
        report("recorded " + std::to_string(session_.simulation().telemetry().samples.size()) +
               " samples to " + file(0).string());
        break;
      case Verb::video:
        render_video(file(0));
        break;
      case Verb::quit:
        quit_ = true;
        break;
    }
  }

  void render_video(const std::filesystem::path& file) {
    const telemetry::Telemetry& telemetry = session_.simulation().telemetry();
    if (telemetry.samples.size() < 2) throw std::invalid_argument("video: nothing recorded yet");
    render::DiveVideoJob job;
    job.video = file;
    job.frame.scene = scene_options_;
    job.camera = camera_.mode;
    const render::DiveVideoResult r = render::render_dive_video(telemetry, job);
    report("video: " + std::to_string(r.frames) + " frames to " + file.string() +
           (r.video_written ? "" : " (ffmpeg missing: PNG frames in " + r.frames_dir.string() + ")"));
  }

  // What the last action did (or why it was refused), shown under the panel's run controls.
  void report(std::string text, bool error = false) {
    status_ = std::move(text);
    status_is_error_ = error;
  }

  // --- drawing -----------------------------------------------------------------------------------------
  void draw_frame(float dt) {
    const int width = window_->width(), height = window_->height();
    const int view_w = std::max(64, width - static_cast<int>(kPanelWidth));
    const int view_h = std::max(64, height - static_cast<int>(kChartsHeight));
    if (!view_fb_ || view_fb_->width() != view_w || view_fb_->height() != view_h)
      view_fb_ = std::make_unique<render::Framebuffer>(view_w, view_h, 0);

    // The 3D view: the renderer's scene for the current state.
    follow_the_run();
    const telemetry::Telemetry& telemetry = session_.simulation().telemetry();
    const render::Timeline timeline(telemetry);
    render::SceneInput in;
    in.timeline = &timeline;
    in.now = session_.simulation().current();
    in.propeller_angle = timeline.propeller_angle(in.now.t);
    in.camera = adjusted_pose(render::camera_pose(camera_, in.now), view_);
    last_pose_ = in.camera;
    animation_time_ += static_cast<double>(dt);
    in.animation_time_s = animation_time_;
    in.width = view_w;
    in.height = view_h;
    view_fb_->bind_for_drawing();
    const auto labels = scene_->draw(in);
    view_fb_->resolve();

    // Into the window's top-left corner (window rows are bottom-up); resolve() left the view bound for
    // reading. The view, the charts and the panel picture tile the window, so it needs no clearing.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glBlitFramebuffer(0, 0, view_w, view_h, 0, height - view_h, view_w, height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    // The strip charts under it, redrawn only when a sample arrives.
    chart_view_.update(telemetry, session_.run_number(), charts_, view_w, height - view_h, seconds(),
                       pending_screenshot_.has_value());
    chart_view_.blit_to(0, 0, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    // The panel.
    ImGui::SetCurrentContext(ui_context_);
    input_.feed(ImGui::GetIO());
    ui_->begin_frame(width, height, dt);
    const render::Fonts& fonts = ui_->fonts();
    ImDrawList* back = ui_->background();
    for (const auto& label : labels) {
      const ImU32 colour = ImGui::ColorConvertFloat4ToU32(
          ImVec4(label.colour[0], label.colour[1], label.colour[2], label.colour[3]));
      back->AddText(fonts.small, fonts.small->FontSize, ImVec2(label.pixel.x(), label.pixel.y() - 7.0F),
                    colour, label.text.c_str());
    }
    mouse_on_view(view_w, view_h);
    PanelState state;
    state.session = &session_;
    state.pace = pace_;
    state.camera = camera_.mode;
    state.frames_per_second = fps_;
    state.status = status_;
    state.status_is_error = status_is_error_;
    state.charts = &charts_;
    state.scenario_file = &scenario_file_;
    state.telemetry_file = &telemetry_file_;
    state.video_file = &video_file_;
    const auto requests =
        draw_side_panel(state, static_cast<float>(view_w), static_cast<float>(width - view_w),
                        static_cast<float>(height), fonts);
    ImGui::Render();  // the layer's context and backend, drawn through the panel's picture
    panel_.render(*ImGui::GetDrawData(), PixelRect{view_w, 0, width - view_w, height}, height);
    for (const auto& r : requests) {
      try {
        execute(r, nullptr);
      } catch (const std::exception& e) {
        report(e.what(), true);  // a refused value stays on screen; the run goes on
      }
    }
  }

  // Orbit, pan and zoom when the mouse is over the 3D view and not over a panel.
  void mouse_on_view(int view_w, int view_h) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool over_view = io.MousePos.x >= 0 && io.MousePos.y >= 0 &&
                           io.MousePos.x < static_cast<float>(view_w) &&
                           io.MousePos.y < static_cast<float>(view_h);
    if (!over_view || io.WantCaptureMouse) return;
    if (io.MouseDown[0])
      view_.orbit_by_pixels(static_cast<double>(io.MouseDelta.x), static_cast<double>(io.MouseDelta.y));
    if (io.MouseDown[1] || io.MouseDown[2])
      view_.pan_by_pixels(last_pose_, static_cast<double>(io.MouseDelta.x),
                          static_cast<double>(io.MouseDelta.y), static_cast<double>(view_h));
    if (io.MouseWheel != 0.0F) view_.zoom_by_wheel(static_cast<double>(io.MouseWheel));
  }

  void after_frame() {
    if (!pending_screenshot_) return;
    const int width = window_->width(), height = window_->height();
    render::write_png(*pending_screenshot_, width, height, read_window(width, height));
    report("screenshot " + pending_screenshot_->string());
    pending_screenshot_.reset();
  }

  void measure_fps(double now) {
    ++fps_frames_;
    if (now - fps_since_ >= 1.0) {
      fps_ = static_cast<double>(fps_frames_) / (now - fps_since_);
      fps_frames_ = 0;
      fps_since_ = now;
    }
  }

  GuiOptions options_;
  std::unique_ptr<render::GlfwContext> window_;
  render::GlInfo gl_;
  std::unique_ptr<render::ImGuiLayer> ui_;
  ImGuiContext* ui_context_;
  WindowInput input_;
  LiveSession session_;
  render::SceneOptions scene_options_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::size_t scene_run_;
  std::unique_ptr<render::Framebuffer> view_fb_;
  render::CameraSettings camera_;
  render::CameraPose last_pose_;
  ViewAdjustment view_;
  StripChartOptions charts_;
  StripChartView chart_view_;
  PanelPicture panel_;
  RunPace pace_;
  PaceClock clock_;
  std::optional<ScriptRunner> script_;
  std::optional<std::string> script_error_;
  std::optional<std::filesystem::path> pending_screenshot_;
  std::string status_, scenario_file_, telemetry_file_, video_file_;
  bool status_is_error_ = false;
  double animation_time_ = 0.0;
  double fps_ = 0.0, fps_since_ = 0.0;
  std::size_t fps_frames_ = 0;
  std::size_t frames_drawn_ = 0;
  bool quit_ = false;
};

}  // namespace

GuiResult run_gui(const scenario::Scenario& scenario, const GuiOptions& options) {
  GuiApp app(scenario, options);
  return app.run();
}

}  // namespace divesim::gui
