// A checked layer over toml++ shared by every DiveSim file format (scenario, vehicle, sweeps):
// typed getters with ranges and units, required and optional keys, and unknown-key detection with
// a "did you mean" suggestion. Errors do not stop the reading: they are collected in the document's
// Diagnostics (file:line:column, full dotted key, what was expected, what was found) and raised
// together as one InputError by TomlDocument::finish().
//
//   TomlDocument doc = TomlDocument::parse_file(path);   // syntax errors throw InputError
//   TableReader physics = doc.root().section("physics");
//   double dt = physics.number_or("step_s", 0.005, Range::open_closed(0, 0.1), "s");
//   doc.finish();                                          // unknown keys + everything collected
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.hpp"
#include "model/types.hpp"

namespace divesim::scenario {

// An interval for a numeric key, printed in messages in interval notation: "in (0, 0.1]", "> 0".
// Infinite bounds mean "unbounded"; values themselves must always be finite.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range non_positive() { return {-std::numeric_limits<double>::infinity(), 0.0, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }

  bool contains(double v) const;
  std::string describe() const;  // "" when unbounded
};

class TomlDocument;

// A view of one table of a document. Cheap to copy; the document must outlive it. A reader of an
// absent optional section has no table: its *_or getters return the fallbacks and its required
// getters report the key as missing.
class TableReader {
 public:
  bool present() const { return table_ != nullptr; }
  const std::string& path() const { return path_; }  // dotted path, "" for the root
  std::string key_path(std::string_view key) const;  // "physics.step_s"
  const std::string& file() const;
  bool has(std::string_view key) const;  // also declares the key as known
  std::size_t size() const;              // keys in the file's table (0 if absent)

  // Numbers (TOML integers are accepted too). unit is printed after the expectation, e.g. "s".
  double number(std::string_view key, const Range& range, std::string_view unit);  // required
  double number_or(std::string_view key, double fallback, const Range& range, std::string_view unit);
  std::optional<double> optional_number(std::string_view key, const Range& range, std::string_view unit);

  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max);

  std::string string(std::string_view key);  // required
  std::string string_or(std::string_view key, std::string_view fallback);
  std::optional<std::string> optional_string(std::string_view key);

  // One of the allowed words; the fallback is used when the key is absent.
  std::string choice_or(std::string_view key, std::span<const std::string_view> allowed,
                        std::string_view fallback);
  std::optional<std::string> optional_choice(std::string_view key, std::span<const std::string_view> allowed);

  bool boolean_or(std::string_view key, bool fallback);

  // An array of exactly three numbers, each checked against range.
  model::Vec3 vec3(std::string_view key, const Range& range, std::string_view unit);  // required
  model::Vec3 vec3_or(std::string_view key, const model::Vec3& fallback, const Range& range,
                      std::string_view unit);

  TableReader section(std::string_view key);  // optional sub-table (absent reader if missing)
  TableReader table(std::string_view key);    // required sub-table
  // [[key]] entries in file order; empty when absent.
  std::vector<TableReader> array_of_tables(std::string_view key);

  // For checks that span several keys: reported at the key if it is in the file, else at this
  // table. message follows "key '<path>': ".
  void error(std::string_view key, const std::string& message);
  // Reported at this table's header; message is complete (no key prefix).
  void table_error(const std::string& message);

  // Position of the key in the file (line, column), or of this table when the key is absent.
  std::pair<std::uint32_t, std::uint32_t> position(std::string_view key) const;

 private:
  friend class TomlDocument;
  TableReader(TomlDocument* doc, const toml::table* table, std::string path, std::uint32_t line,
              std::uint32_t column);

  const toml::node* find(std::string_view key) const;
  void declare(std::string_view key) const;
  void report(std::string_view key, const std::string& message) const;
  void report_at(const toml::node& node, std::string_view key, const std::string& message) const;
  std::optional<double> read_number(const toml::node& node, std::string_view key, const Range& range,
                                    std::string_view unit) const;

  TomlDocument* doc_;
  const toml::table* table_;
  std::string path_;
  std::uint32_t line_, column_;  // where this table starts (for "missing key" messages)
};

class TomlDocument {
 public:
  // Syntax errors and unreadable files throw InputError at once (toml++ stops at the first).
  static TomlDocument parse_file(const std::filesystem::path& path);
  // display_name is what messages call the file.
  static TomlDocument parse_string(std::string_view text, const std::string& display_name);

  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  TableReader root();
  common::Diagnostics& diagnostics() { return *diag_; }
  const std::string& file() const { return diag_->file(); }

  // Reports every key no reader asked for (with a suggestion among the keys that were asked for
  // in the same table), then throws InputError if anything at all was reported.
  void finish();

 private:
  friend class TableReader;
  TomlDocument(std::unique_ptr<toml::table> root, std::string file);
  void check_unknown(const toml::table& table, const std::string& path);

  std::unique_ptr<toml::table> root_;
  std::unique_ptr<common::Diagnostics> diag_;
  // Keys each visited table was asked for (present or not): the "known" keys of that table.
  std::map<const toml::table*, std::vector<std::string>> known_;
};

}  // namespace divesim::scenario
