#include "common/input_error.hpp"

#include <algorithm>
#include <limits>

namespace divesim::common {
namespace {

std::string join(const std::vector<std::string>& messages, std::size_t total) {
  std::string text;
  for (const auto& m : messages) {
    if (!text.empty()) text += '\n';
    text += m;
  }
  if (total > messages.size()) {
    text += "\n(" + std::to_string(total - messages.size()) + " more error" +
            (total - messages.size() == 1 ? "" : "s") + " not shown)";
  }
  return text;
}

}  // namespace

InputError::InputError(std::vector<std::string> messages, std::size_t total)
    : std::runtime_error(join(messages, std::max(total, messages.size()))),
      messages_(std::move(messages)),
      total_(std::max(total, messages_.size())) {}

std::string location_prefix(const std::string& file, std::uint32_t line, std::uint32_t column) {
  if (line == 0) return file + ": ";
  return file + ":" + std::to_string(line) + ":" + std::to_string(column == 0 ? 1 : column) + ": ";
}

void Diagnostics::error(std::uint32_t line, std::uint32_t column, const std::string& message) {
  errors_.push_back({line, column, location_prefix(file_, line, column) + message});
}

void Diagnostics::append(const InputError& other) {
  for (const auto& m : other.messages()) {
    errors_.push_back({std::numeric_limits<std::uint32_t>::max(), 0, m});
  }
}

void Diagnostics::throw_if_any() const {
  if (errors_.empty()) return;
  // File order reads best; stable so that two errors at one place keep the order they were found.
  std::vector<Entry> sorted = errors_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  std::vector<std::string> shown;
  for (std::size_t i = 0; i < sorted.size() && i < max_reported; ++i) shown.push_back(sorted[i].text);
  throw InputError(std::move(shown), sorted.size());
}

}  // namespace divesim::common
