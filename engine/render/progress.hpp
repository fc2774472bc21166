// A progress bar with rate and ETA on stderr for long renders. On a terminal it redraws one line; in a log
// (not a TTY) it prints a line every 10 %. The clock is read for this display only: no output file depends
// on it.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace divesim::render {

class Progress {
 public:
  Progress(std::string what, std::size_t total);
  void update(std::size_t done);
  void finish();
  double elapsed_s() const;

 private:
  std::string what_;
  std::size_t total_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace divesim::render
