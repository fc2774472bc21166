// Bad input from a file a person wrote (scenario, vehicle, sweep, telemetry). Every message starts
// with "file:line:column:" and names the key and what was expected, so an editor can jump to it.
// The app turns InputError into exit status 2.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace divesim::common {

class InputError : public std::runtime_error {
 public:
  // messages: the reported errors (already prefixed with their location); total: how many were
  // found in all (>= messages.size()), so the text can say how many were left out.
  explicit InputError(std::vector<std::string> messages, std::size_t total = 0);
  const std::vector<std::string>& messages() const noexcept { return messages_; }
  std::size_t total() const noexcept { return total_; }

 private:
  std::vector<std::string> messages_;
  std::size_t total_;
};

// Collects the errors of one file so a user sees several at once instead of fixing them one run at
// a time. Lines and columns are 1-based; 0 means "unknown" and is left out of the prefix.
class Diagnostics {
 public:
  static constexpr std::size_t max_reported = 8;

  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  const std::string& file() const noexcept { return file_; }
  void error(std::uint32_t line, std::uint32_t column, const std::string& message);
  // Errors of another file this one refers to (e.g. the vehicle file of a scenario): kept verbatim,
  // listed after this file's own errors.
  void append(const InputError& other);
  std::size_t count() const noexcept { return errors_.size(); }
  bool empty() const noexcept { return errors_.empty(); }
  // Throws InputError with the first max_reported errors in file order; does nothing when empty.
  void throw_if_any() const;

 private:
  struct Entry {
    std::uint32_t line, column;
    std::string text;
  };
  std::string file_;
  std::vector<Entry> errors_;
};

// "file:line:column: " (or "file: " when the position is unknown).
std::string location_prefix(const std::string& file, std::uint32_t line, std::uint32_t column);

}  // namespace divesim::common
