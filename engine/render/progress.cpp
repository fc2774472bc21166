#include "render/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace divesim::render {
namespace {

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(std::max(0.0, seconds) + 0.5);
  char text[32];
  std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)),
      total_(std::max<std::size_t>(total, 1)),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(std::size_t done) {
  const auto now = std::chrono::steady_clock::now();
  const double fraction = static_cast<double>(std::min(done, total_)) / static_cast<double>(total_);
  const double elapsed = elapsed_s();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - std::min(done, total_)) / rate : 0.0;
  if (tty_) {
    if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '-');
    std::fprintf(stderr, "\r%s [%s] %3.0f%% %zu/%zu  %.1f/s  ETA %s ", what_.c_str(), bar.c_str(),
                 100.0 * fraction, done, total_, rate, clock_text(eta).c_str());
    std::fflush(stderr);
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %3d%% %zu/%zu  %.1f/s  ETA %s\n", what_.c_str(), decile * 10, done, total_, rate,
                 clock_text(eta).c_str());
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  update(total_);
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace divesim::render
