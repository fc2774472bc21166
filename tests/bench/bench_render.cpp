// Renderer speed (not in ctest): one 720p frame (scene + HUD + readback) with and without MSAA, x264
// encoding alone, and rendering overlapped with encoding (on ffmpeg's own thread), per x264 preset. The
// figures behind the choice of the default preset (README "Rendering speed"). Run:
//   ./build/<dir>/tests/bench/bench_render --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <time.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/frame_renderer.hpp"
#include "render/gl_loader.hpp"
#include "render/osmesa_context.hpp"
#include "render/video_writer.hpp"
#include "unit/render/render_hooks.hpp"
#include "unit/render/synthetic_telemetry.hpp"

namespace {

using namespace divesim;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kFrames = 150;  // 5 s of 30 fps video per encode iteration
const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster"};

void ensure_gl() {
  static std::unique_ptr<render::OsmesaContext> context;
  if (context) return;
  context = std::make_unique<render::OsmesaContext>(16, 16);
  render::load_gl(*context);
}

const telemetry::Telemetry& dive() {
  static const telemetry::Telemetry telemetry = render::testing::synthetic_dive(60.0, 10.0);
  return telemetry;
}

// CPU time of the whole process (all llvmpipe threads, not just this one) [ms]: what a frame costs the
// machine, which is what competes with x264 for the other core.
double process_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "divesim_bench_render";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// A dive long enough for the HUD's strip charts to scroll: past their 120 s window, every frame's time
// axis differs from the last one's.
const telemetry::Telemetry& long_dive() {
  static const telemetry::Telemetry telemetry = render::testing::synthetic_dive(300.0, 10.0);
  return telemetry;
}

// Renders and reads back one frame per iteration, stepping through 60 s of the dive from t0; reports
// the process's CPU per frame besides the wall time. `adjust` changes the renderer before the first frame.
void render_frames(benchmark::State& state, const render::FrameSettings& settings,
                   const telemetry::Telemetry& telemetry = dive(), double t0 = 0.0,
                   const std::function<void(render::FrameRenderer&)>& adjust = {}) {
  ensure_gl();
  render::FrameRenderer renderer(settings);
  if (adjust) adjust(renderer);
  const render::Timeline timeline(telemetry);
  render::CameraSettings camera;
  std::vector<std::uint8_t> rgbx;  // as a video reads its frames
  double t = t0;
  const double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    renderer.render(timeline, t, camera, t, 1.0F / 30.0F);
    renderer.read_rgbx(rgbx);
    benchmark::DoNotOptimize(rgbx.data());
    t = t + 1.0 / 30.0 > t0 + 60.0 ? t0 : t + 1.0 / 30.0;
  }
  state.counters["cpu_ms_per_frame"] =
      (process_cpu_ms() - cpu_start) / static_cast<double>(state.iterations());
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderFrame720p(benchmark::State& state) {
  render::FrameSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.msaa = static_cast<int>(state.range(0));
  render_frames(state, settings);
  state.SetLabel(settings.msaa > 1 ? "4x MSAA" : "no MSAA");
}
BENCHMARK(BM_RenderFrame720p)
    ->Arg(0)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(kFrames);

// The same frames 150-210 s into a 300 s dive, where the strip charts' time axis scrolls.
void BM_RenderFrameScrollingCharts720p(benchmark::State& state) {
  render::FrameSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  render_frames(state, settings, long_dive(), 150.0);
}
BENCHMARK(BM_RenderFrameScrollingCharts720p)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(kFrames);

// What the parts of a frame cost: the same frames with one part left out (0: none), compared with
// BM_RenderFrame720p/0 in the same run.
void BM_FrameWithout720p(benchmark::State& state) {
  static const char* const kLeftOut[] = {
      "nothing", "text panels", "strip charts", "reference",
      "trail",   "depth ruler", "vehicle",      "the HUD's fixed-layer cache"};
  render::FrameSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  const auto leave_out = [part = state.range(0)](render::FrameRenderer& renderer) {
    using render::testing::RenderHooks;
    auto& scene = RenderHooks::scene_variant(renderer);
    auto& hud = RenderHooks::hud_variant(renderer);
    switch (part) {
      case 1:
        hud.panels = false;
        break;
      case 2:
        hud.charts = false;
        break;
      case 3:
        scene.reference = false;
        break;
      case 4:
        scene.trail = false;
        break;
      case 5:
        scene.ruler = false;
        break;
      case 6:
        scene.vehicle = false;
        break;
      case 7:
        hud.cache_fixed_layer = false;
        break;
      default:
        break;
    }
  };
  render_frames(state, settings, dive(), 0.0, leave_out);
  state.SetLabel(std::string("without ") + kLeftOut[state.range(0)]);
}
BENCHMARK(BM_FrameWithout720p)
    ->DenseRange(0, 7)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(kFrames);

// The readback alone, part of every frame's cost above: /0 as RGB (stills, tests), /1 as RGBX (videos).
void BM_Read720p(benchmark::State& state) {
  ensure_gl();
  render::FrameSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  render::FrameRenderer renderer(settings);
  const render::Timeline timeline(dive());
  renderer.render(timeline, 10.0, render::CameraSettings{}, 10.0, 1.0F / 30.0F);
  std::vector<std::uint8_t> pixels;
  const double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    if (state.range(0) == 0) {
      renderer.read_rgb(pixels);
    } else {
      renderer.read_rgbx(pixels);
    }
    benchmark::DoNotOptimize(pixels.data());
  }
  state.counters["cpu_ms_per_frame"] =
      (process_cpu_ms() - cpu_start) / static_cast<double>(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "RGB" : "RGBX");
}
BENCHMARK(BM_Read720p)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(kFrames);

// Frames rendered once, then only encoded: what ffmpeg alone needs for them.
void BM_EncodeOnly720p(benchmark::State& state) {
  ensure_gl();
  static std::vector<std::vector<std::uint8_t>> frames;
  if (frames.empty()) {
    render::FrameSettings settings;
    render::FrameRenderer renderer(settings);
    const render::Timeline timeline(dive());
    render::CameraSettings camera;
    for (int k = 0; k < kFrames; ++k) {
      frames.emplace_back();
      renderer.render(timeline, k / 30.0, camera, k / 30.0, 1.0F / 30.0F);
      renderer.read_rgbx(frames.back());
    }
  }
  render::VideoEncoding encoding;
  encoding.preset = kPresets[state.range(0)];
  for (auto _ : state) {
    render::VideoWriter video(scratch("encode_only.mp4"), kWidth, kHeight, 30.0, encoding);
    for (const auto& frame : frames) video.write(frame);
    video.finish();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames, benchmark::Counter::kIsRate);
  state.SetLabel(encoding.preset);
}
BENCHMARK(BM_EncodeOnly720p)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The real pipeline, as `divesim render` runs it: render and read back on this thread, encode on
// ffmpeg's, overlapped through the writer queue.
void BM_RenderAndEncode720p(benchmark::State& state) {
  ensure_gl();
  render::FrameRenderer renderer(render::FrameSettings{});
  const render::Timeline timeline(dive());
  render::CameraSettings camera;
  render::VideoEncoding encoding;
  encoding.preset = kPresets[state.range(0)];
  std::vector<std::uint8_t> rgbx;
  const double cpu_start = process_cpu_ms();
  for (auto _ : state) {
    render::VideoWriter video(scratch("pipeline.mp4"), kWidth, kHeight, 30.0, encoding);
    for (int k = 0; k < kFrames; ++k) {
      renderer.render(timeline, k / 30.0, camera, k / 30.0, 1.0F / 30.0F);
      renderer.read_rgbx(rgbx);
      video.take(rgbx);
    }
    video.finish();
  }
  state.counters["renderer_cpu_ms_per_frame"] =
      (process_cpu_ms() - cpu_start) / (static_cast<double>(state.iterations()) * kFrames);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames, benchmark::Counter::kIsRate);
  state.SetLabel(encoding.preset);
}
BENCHMARK(BM_RenderAndEncode720p)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
