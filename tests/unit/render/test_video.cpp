// The MP4 is a valid H.264 video with the asked size, frame count and duration; the same frames give the
// same bytes; and no failure (unwritable directory, killed or missing encoder) leaves a file under the
// final name.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <iterator>
#include <string>

#include "common/atomic_file.hpp"
#include "ffprobe.hpp"
#include "gl_test_context.hpp"
#include "image_analysis.hpp"
#include "render/dive_video.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_sequence.hpp"
#include "render/video_writer.hpp"
#include "render_hooks.hpp"
#include "synthetic_telemetry.hpp"

namespace divesim::render {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::path(DIVESIM_BINARY_DIR) / "test_outputs" / "render" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small, quiet dive-video job: frame size, frame rate, sim seconds per video second; the whole run
// unless t0 / t1 are set by the test.
DiveVideoJob small_job(int width, int height, double fps, double speed) {
  DiveVideoJob job;
  job.frame.width = width;
  job.frame.height = height;
  job.fps = fps;
  job.speed = speed;
  job.progress = false;
  return job;
}

// A frame whose content moves, so the encoder has real work and frames differ.
// RGBX, as the sinks take frames; the fourth byte varies too, and must not matter.
std::vector<std::uint8_t> pattern(int width, int height, int k) {
  std::vector<std::uint8_t> rgbx(static_cast<std::size_t>(width * height * 4));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      auto* p = rgbx.data() + (y * width + x) * 4;
      p[0] = static_cast<std::uint8_t>((x + 3 * k) & 255);
      p[1] = static_cast<std::uint8_t>((y * 2 + k) & 255);
      p[2] = static_cast<std::uint8_t>(((x ^ y) + k) & 255);
      p[3] = static_cast<std::uint8_t>((x * y + k) & 255);
    }
  }
  return rgbx;
}

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string bytes_of(const fs::path& file) {
  std::string bytes(static_cast<std::size_t>(fs::file_size(file)), '\0');
  std::ifstream in(file, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

void write_video(const fs::path& target, int frames) {
  VideoWriter video(target, 320, 240, 30.0);
  for (int k = 0; k < frames; ++k) video.write(pattern(320, 240, k));
  video.finish();
}

TEST(VideoWriter, WritesAValidH264VideoWithTheRightSizeFramesAndDuration) {
  const auto dir = fresh_dir("valid");
  const auto target = dir / "clip.mp4";
  write_video(target, 45);
  ASSERT_TRUE(fs::exists(target));
  const auto facts = testing::probe(target);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.pix_fmt, "yuv420p");
  EXPECT_EQ(facts.width, 320);
  EXPECT_EQ(facts.height, 240);
  EXPECT_EQ(facts.frames, 45);
  EXPECT_NEAR(facts.duration_s, 1.5, 0.05);
  EXPECT_EQ(files_in(dir), 1U) << "the temporary must be gone";
}

TEST(VideoWriter, SameFramesGiveTheSameBytes) {
  const auto dir = fresh_dir("reproducible");
  write_video(dir / "a.mp4", 20);
  write_video(dir / "b.mp4", 20);
  EXPECT_EQ(bytes_of(dir / "a.mp4"), bytes_of(dir / "b.mp4"));
}

TEST(VideoWriter, TheFourthByteOfAPixelIsIgnored) {
  const auto dir = fresh_dir("rgbx");
  write_video(dir / "a.mp4", 12);
  VideoWriter video(dir / "b.mp4", 320, 240, 30.0);
  for (int k = 0; k < 12; ++k) {
    auto frame = pattern(320, 240, k);
    for (std::size_t i = 3; i < frame.size(); i += 4) frame[i] = 0;
    video.write(frame);
  }
  video.finish();
  EXPECT_EQ(bytes_of(dir / "a.mp4"), bytes_of(dir / "b.mp4"));
}

TEST(VideoWriter, TakingFramesGivesTheSameVideoAsCopyingThem) {
  const auto dir = fresh_dir("take");
  write_video(dir / "a.mp4", 12);
  VideoWriter video(dir / "b.mp4", 320, 240, 30.0);
  std::vector<std::uint8_t> frame;
  for (int k = 0; k < 12; ++k) {
    frame = pattern(320, 240, k);
    video.take(frame);
    ASSERT_EQ(frame.size(), 320U * 240U * 4U) << "take hands back a buffer of the frame's size";
  }
  video.finish();
  EXPECT_EQ(bytes_of(dir / "a.mp4"), bytes_of(dir / "b.mp4"));
}

TEST(VideoWriter, UnwritableDirectoryLeavesNoFile) {
  const auto dir = fresh_dir("unwritable");
  std::ofstream(dir / "not_a_dir") << "x";
  const auto target = dir / "not_a_dir" / "clip.mp4";  // a path under a regular file cannot exist
  EXPECT_THROW(
      {
        VideoWriter video(target, 320, 240, 30.0);
        for (int k = 0; k < 10; ++k) video.write(pattern(320, 240, k));
        video.finish();
      },
      std::exception);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(files_in(dir), 1U);
}

TEST(VideoWriter, KilledEncoderLeavesNoPartialFile) {
  const auto dir = fresh_dir("killed");
  const auto target = dir / "clip.mp4";
  bool threw = false;
  try {
    VideoWriter video(target, 320, 240, 30.0);
    for (int k = 0; k < 10; ++k) video.write(pattern(320, 240, k));
    ASSERT_EQ(kill(testing::RenderHooks::encoder_pid(video), SIGKILL), 0);
    for (int k = 10; k < 200; ++k) video.write(pattern(320, 240, k));  // throws once the pipe is broken
    video.finish();
  } catch (const common::OutputError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("clip.mp4"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(files_in(dir), 0U) << "the temporary must be removed too";
}

TEST(VideoWriter, AbandonedWriterRemovesItsTemporary) {
  const auto dir = fresh_dir("abandoned");
  {
    VideoWriter video(dir / "clip.mp4", 320, 240, 30.0);
    for (int k = 0; k < 5; ++k) video.write(pattern(320, 240, k));
  }  // no finish(): e.g. an exception unwound the render loop
  EXPECT_EQ(files_in(dir), 0U);
}

TEST(VideoWriter, RejectsOddSizesForYuv420) {
  EXPECT_THROW(VideoWriter(fresh_dir("odd") / "clip.mp4", 321, 240, 30.0), std::invalid_argument);
}

TEST(VideoWriter, MissingEncoderIsReportedAsUnavailable) {
  VideoEncoding encoding;
  encoding.ffmpeg = "/nonexistent/ffmpeg";
  EXPECT_THROW(VideoWriter(fresh_dir("missing") / "clip.mp4", 320, 240, 30.0, encoding), EncoderUnavailable);
}

TEST(DiveVideo, RendersTheSpanAtTheRequestedSpeedIntoAVideo) {
  testing::ensure_gl();
  const auto dir = fresh_dir("dive");
  const auto telemetry = testing::synthetic_dive(30.0, 10.0);
  DiveVideoJob job = small_job(320, 180, 10.0, 2.0);
  job.video = dir / "dive.mp4";
  job.t0 = 4.0;
  job.t1 = 14.0;
  const auto result = render_dive_video(telemetry, job);
  EXPECT_EQ(result.frames, 51U);  // 10 s at 2x is 5 s of video at 10 fps, both ends shown
  const auto facts = testing::probe(job.video);
  EXPECT_EQ(facts.codec, "h264");
  EXPECT_EQ(facts.frames, 51);
  EXPECT_EQ(facts.width, 320);
  EXPECT_NEAR(facts.duration_s, 5.1, 0.05);
}

// Every written frame is the state at its own time, in order, the last one included: the same pixels as
// a renderer drawing and reading each frame on its own.
TEST(DiveVideo, EachFrameShowsTheStateAtItsTimeInOrder) {
  testing::ensure_gl();
  const auto dir = fresh_dir("frame_order");
  const auto telemetry = testing::synthetic_dive(30.0, 10.0);
  DiveVideoJob job =
      small_job(160, 90, 2.0, 5.0);  // 2.5 s of dive between frames: each differs from the next
  job.frames_dir = dir / "frames";
  job.t0 = 0.0;
  job.t1 = 10.0;
  const auto result = render_dive_video(telemetry, job);
  ASSERT_EQ(result.frames, 5U);

  FrameRenderer direct(job.frame);  // one framebuffer, read right after drawing
  const Timeline timeline(telemetry, job.speed);
  CameraSettings camera;
  camera.mode = job.camera;
  camera.tripod = tripod_for(timeline.at(0.0));
  camera.orbit_period_s = 20.0 * job.speed;
  for (std::size_t k = 0; k < result.frames; ++k) {
    const double video_time = static_cast<double>(k) / job.fps;
    direct.render(timeline, video_time * job.speed, camera, video_time, static_cast<float>(1.0 / job.fps));
    testing::Image expected{job.frame.width, job.frame.height, {}};
    direct.read_rgb(expected.rgb);
    const testing::Image written = testing::read_png(job.frames_dir / PngSequence::frame_name(k));
    ASSERT_EQ(written.rgb.size(), expected.rgb.size()) << "frame " << k;
    EXPECT_EQ(written.rgb, expected.rgb)
        << "frame " << k << " is not the state at t = " << video_time * job.speed << " s";
  }
}

TEST(DiveVideo, FallsBackToPngFramesWithoutAnEncoder) {
  testing::ensure_gl();
  const auto dir = fresh_dir("fallback");
  DiveVideoJob job = small_job(160, 90, 5.0, 10.0);
  job.video = dir / "dive.mp4";
  job.encoding.ffmpeg = "/nonexistent/ffmpeg";
  const auto result = render_dive_video(testing::synthetic_dive(20.0, 10.0), job);
  EXPECT_FALSE(result.video_written);
  EXPECT_FALSE(fs::exists(job.video));
  EXPECT_EQ(result.frames, 11U);
  EXPECT_EQ(files_in(dir / "frames"), 11U);
  EXPECT_TRUE(fs::exists(dir / "frames" / PngSequence::frame_name(10)));
}

TEST(DiveVideo, DefaultSpeedMakesA600SecondDiveAbout50Seconds) {
  EXPECT_DOUBLE_EQ(default_video_speed(600.0), 12.0);
  EXPECT_DOUBLE_EQ(default_video_speed(30.0), 1.0);
  EXPECT_EQ(frame_count(600.0, 12.0, 30.0), 1501U);
}

}  // namespace
}  // namespace divesim::render
