#include "render/video_writer.hpp"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <sstream>

#include "common/atomic_file.hpp"

extern char** environ;

namespace divesim::render {
namespace {

constexpr std::size_t kQueueFrames = 3;  // ~8 MB at 720p: enough to absorb jitter, flat memory
constexpr std::size_t kLogLimit = 4096;
constexpr int kPipeBytes = 1 << 20;

std::string fps_text(double fps) {
  std::ostringstream out;
  out.precision(10);
  out << fps;
  return out.str();
}

}  // namespace

VideoWriter::VideoWriter(std::filesystem::path target, int width, int height, double fps,
                         const VideoEncoding& encoding)
    : target_(std::move(target)),
      frame_bytes_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U),
      queue_(kQueueFrames, frame_bytes_) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video size must be positive and even (yuv420p), got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (!(fps > 0.0)) throw std::invalid_argument("video fps must be positive");
  temp_ = std::make_unique<common::AtomicFile>(target_);

  const std::vector<std::string> args = {encoding.ffmpeg,
                                         "-hide_banner",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-f",
                                         "rawvideo",
                                         "-pix_fmt",
                                         "rgb0",
                                         "-s",
                                         std::to_string(width) + "x" + std::to_string(height),
                                         "-r",
                                         fps_text(fps),
                                         "-i",
                                         "pipe:0",
                                         "-an",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         encoding.preset,
                                         "-crf",
                                         std::to_string(encoding.crf),
                                         "-threads",
                                         std::to_string(encoding.threads),
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-fflags",
                                         "+bitexact",
                                         "-movflags",
                                         "+faststart",
                                         "-f",
                                         "mp4",
                                         temp_->temp_path().string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int in_pipe[2], err_pipe[2];
  if (pipe2(in_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe for ffmpeg: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  // ffmpeg in a process group of its own: Ctrl-C in a terminal signals the whole foreground group, and
  // ffmpeg would end its file on its own at SIGINT while frames are still coming. This way only divesim
  // sees the signal and closes the pipe, and ffmpeg finishes the video from what it was given; if divesim
  // dies, ffmpeg sees the end of its input and exits too.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int rc = posix_spawnp(&pid_, encoding.ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(in_pipe[0]);
  close(err_pipe[1]);
  if (rc != 0) {
    close(in_pipe[1]);
    close(err_pipe[0]);
    pid_ = -1;
    throw EncoderUnavailable("cannot start '" + encoding.ffmpeg + "' (" + std::strerror(rc) +
                             "); install Debian's ffmpeg package for MP4 output");
  }
  stdin_fd_ = in_pipe[1];
  stderr_fd_ = err_pipe[0];
  // A 1 MiB pipe (the unprivileged maximum) instead of 64 KiB: a 720p frame then crosses in 3 writes
  // and reads, not 43, so the encoder and the writer wake each other up far less often. Best effort:
  // a smaller limit only costs wake-ups.
  static_cast<void>(fcntl(stdin_fd_, F_SETPIPE_SZ, kPipeBytes));
  log_reader_ = std::thread([this] {
    char buffer[512];
    ssize_t n = 0;
    while ((n = read(stderr_fd_, buffer, sizeof(buffer))) > 0 || (n < 0 && errno == EINTR)) {
      if (n > 0 && encoder_log_.size() < kLogLimit) encoder_log_.append(buffer, static_cast<std::size_t>(n));
    }
  });
  writer_ = std::thread([this] { writer_loop(); });
}

VideoWriter::~VideoWriter() {
  if (!finished_) abort_encoder();
}

void VideoWriter::writer_loop() {
  // A dead encoder must give EPIPE here, not a SIGPIPE that would kill the whole program. Blocking it in
  // this thread only leaves the rest of the process's signal handling alone.
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  while (FrameQueue::Frame* frame = queue_.next()) {
    if (!failed_) {
      const std::uint8_t* data = frame->data();
      std::size_t left = frame->size();
      while (left > 0) {
        const ssize_t n = ::write(stdin_fd_, data, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          failure_ = std::string("the encoder stopped reading frames (") + std::strerror(errno) + ")";
          failed_ = true;
          break;
        }
        data += n;
        left -= static_cast<std::size_t>(n);
      }
    }
    queue_.release(frame);  // keep draining after a failure so the producer never blocks
  }
  close(stdin_fd_);  // end of input: ffmpeg flushes and writes the file
  stdin_fd_ = -1;
}

FrameQueue::Frame* VideoWriter::free_frame_for(const std::vector<std::uint8_t>& rgbx) {
  if (finished_) throw std::logic_error("VideoWriter::write after finish");
  if (rgbx.size() != frame_bytes_) throw std::invalid_argument("frame size does not match the video size");
  if (failed_) throw common::OutputError("video " + target_.string() + ": " + failure_ + "\n" + encoder_log_);
  return queue_.acquire();
}

void VideoWriter::write(const std::vector<std::uint8_t>& rgbx) {
  FrameQueue::Frame* frame = free_frame_for(rgbx);
  std::memcpy(frame->data(), rgbx.data(), frame_bytes_);
  queue_.submit(frame);
  ++frames_;
}

void VideoWriter::take(std::vector<std::uint8_t>& rgbx) {
  FrameQueue::Frame* frame = free_frame_for(rgbx);
  frame->swap(rgbx);
  queue_.submit(frame);
  ++frames_;
}

std::string VideoWriter::wait_for_encoder() {
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) return std::string("waitpid failed: ") + std::strerror(errno);
  }
  pid_ = -1;
  if (log_reader_.joinable()) log_reader_.join();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  stderr_fd_ = -1;
  if (WIFSIGNALED(status)) return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    return "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status));
  }
  return {};
}

void VideoWriter::finish() {
  if (finished_) return;
  finished_ = true;
  queue_.close();
  if (writer_.joinable()) writer_.join();
  std::string why = wait_for_encoder();
  if (why.empty() && failed_) why = failure_;
  if (why.empty() && frames_ == 0) why = "no frames were rendered";
  if (!why.empty()) {
    temp_.reset();  // removes the temporary
    throw common::OutputError("video " + target_.string() + " not written: " + why +
                              (encoder_log_.empty() ? "" : "\nffmpeg: " + encoder_log_));
  }
  temp_->commit();
}

void VideoWriter::abort_encoder() {
  finished_ = true;
  failed_ = true;
  queue_.close();
  if (pid_ > 0) kill(pid_, SIGKILL);  // the writer thread may be blocked on a full pipe
  if (writer_.joinable()) writer_.join();
  if (pid_ > 0) wait_for_encoder();
  if (log_reader_.joinable()) log_reader_.join();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  temp_.reset();
}

}  // namespace divesim::render
