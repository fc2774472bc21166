#include "common/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace divesim::common {
namespace {

std::filesystem::path temp_name_for(const std::filesystem::path& target) {
  std::string name = ".";
  name += target.stem().string();
  name += ".tmp-" + std::to_string(::getpid());
  name += target.extension().string();
  return target.parent_path() / name;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temp_(temp_name_for(target_)) {}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  std::error_code ec;
  std::filesystem::remove(temp_, ec);  // best effort: nothing useful to do on failure here
}

std::ostream& AtomicFile::stream() {
  if (!out_.is_open()) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw OutputError("cannot create '" + temp_.string() + "': " + std::strerror(errno));
  }
  return out_;
}

void AtomicFile::commit() {
  if (out_.is_open()) {
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    out_.close();
    if (!ok || out_.fail())
      throw OutputError("cannot write '" + temp_.string() + "': " + std::strerror(errno));
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw OutputError("cannot rename '" + temp_.string() + "' to '" + target_.string() +
                      "': " + std::strerror(errno));
  }
  committed_ = true;
}

void write_atomically(const std::filesystem::path& target, std::string_view contents) {
  AtomicFile file(target);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.commit();
}

void ensure_writable_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create output directory '" + dir.string() + "': " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw OutputError("output path '" + dir.string() + "' is not a directory");
  const auto probe = dir / (".divesim-probe-" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f)
    throw OutputError("output directory '" + dir.string() + "' is not writable: " + std::strerror(errno));
  std::fclose(f);
  std::filesystem::remove(probe, ec);
}

}  // namespace divesim::common
