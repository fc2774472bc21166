// Outputs appear complete or not at all: each is written to a temporary name in the target's own
// directory (so the final rename is atomic on POSIX file systems) and renamed when complete. An
// interrupted or failed run leaves no half-written telemetry.csv, PNG or video behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace divesim::common {

// A file could not be created, written or renamed; the message names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

class AtomicFile {
 public:
  // The temporary is ".<stem>.tmp-<pid><extension>" beside target: hidden, unique per process, and
  // with the target's extension kept so tools that go by it (ffmpeg, image writers) still work.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // A binary stream on the temporary (opened on first use).
  std::ostream& stream();
  // For writers that open files by name themselves (stbi_write_png, ffmpeg): write here, then commit().
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }

  // Flushes and closes the stream, then renames the temporary over the target. Throws OutputError.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// The whole contents in one go.
void write_atomically(const std::filesystem::path& target, std::string_view contents);

// Creates dir (and parents) if needed and proves it is writable by creating and removing a probe
// file, so a run fails before its work rather than after. Throws OutputError.
void ensure_writable_directory(const std::filesystem::path& dir);

}  // namespace divesim::common
