#include "scenario/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/number_format.hpp"
#include "common/suggest.hpp"
#include "common/text_file.hpp"

namespace divesim::scenario {
namespace {

// -0.0 read as 0.0. A resolved copy writes numbers in their shortest form, and TOML reads "-0" as the
// integer 0, so a kept sign would make the copy load differently (found by fuzz_scenario); no
// quantity here means anything different at -0.
double without_negative_zero(double v) {
  return v + 0.0;
}

std::string describe_value(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::integer:
      return std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point:
      return common::format_number(n.as_floating_point()->get());
    case toml::node_type::string:
      return "\"" + n.as_string()->get() + "\"";
    case toml::node_type::boolean:
      return n.as_boolean()->get() ? "true" : "false";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string expect_number(const Range& range, std::string_view unit) {
  std::string text = "a number";
  if (const auto r = range.describe(); !r.empty()) text += " " + r;
  if (!unit.empty()) text += " " + std::string(unit);
  return text;
}

std::string quoted_list(std::span<const std::string_view> words) {
  std::string text;
  for (const auto w : words) {
    if (!text.empty()) text += ", ";
    text += '"';
    text += w;
    text += '"';
  }
  return text;
}

std::uint32_t to_u32(toml::source_index v) {
  return static_cast<std::uint32_t>(v);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Range

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + common::format_number(lo) + ", " +
           common::format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + common::format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + common::format_number(hi);
  return "";
}

// ---------------------------------------------------------------------------------------------
// TableReader

TableReader::TableReader(TomlDocument* doc, const toml::table* table, std::string path, std::uint32_t line,
                         std::uint32_t column)
    : doc_(doc), table_(table), path_(std::move(path)), line_(line), column_(column) {}

const std::string& TableReader::file() const {
  return doc_->file();
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TableReader::declare(std::string_view key) const {
  if (!table_) return;
  auto& keys = doc_->known_[table_];
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.emplace_back(key);
}

const toml::node* TableReader::find(std::string_view key) const {
  declare(key);
  return table_ ? table_->get(key) : nullptr;
}

bool TableReader::has(std::string_view key) const {
  return find(key) != nullptr;
}

std::size_t TableReader::size() const {
  return table_ ? table_->size() : 0;
}

std::pair<std::uint32_t, std::uint32_t> TableReader::position(std::string_view key) const {
  if (table_) {
    if (const auto it = table_->find(key); it != table_->end()) {
      return {to_u32(it->first.source().begin.line), to_u32(it->first.source().begin.column)};
    }
  }
  return {line_, column_};
}

void TableReader::report(std::string_view key, const std::string& message) const {
  const auto [line, column] = position(key);
  doc_->diagnostics().error(line, column, "key '" + key_path(key) + "': " + message);
}

void TableReader::report_at(const toml::node& node, std::string_view key, const std::string& message) const {
  doc_->diagnostics().error(to_u32(node.source().begin.line), to_u32(node.source().begin.column),
                            "key '" + key_path(key) + "': " + message);
}

void TableReader::error(std::string_view key, const std::string& message) {
  report(key, message);
}

void TableReader::table_error(const std::string& message) {
  doc_->diagnostics().error(line_, column_, message);
}

std::optional<double> TableReader::read_number(const toml::node& node, std::string_view key,
                                               const Range& range, std::string_view unit) const {
  double v = 0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    v = without_negative_zero(f->get());
  } else {
    report(key, "expected " + expect_number(range, unit) + ", got " + describe_value(node));
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    report(key, "expected a finite number" + std::string(range.describe().empty() ? "" : " ") +
                    range.describe() + (unit.empty() ? "" : " ") + std::string(unit) + ", got " +
                    describe_value(node));
    return std::nullopt;
  }
  if (!range.contains(v)) {
    report(key, "expected " + expect_number(range, unit) + ", got " + describe_value(node));
    return std::nullopt;
  }
  return v;
}

double TableReader::number(std::string_view key, const Range& range, std::string_view unit) {
  const toml::node* node = find(key);
  if (!node) {
    report(key, "required key is missing; expected " + expect_number(range, unit));
    return std::numeric_limits<double>::quiet_NaN();
  }
  return read_number(*node, key, range, unit).value_or(std::numeric_limits<double>::quiet_NaN());
}

double TableReader::number_or(std::string_view key, double fallback, const Range& range,
                              std::string_view unit) {
  return optional_number(key, range, unit).value_or(fallback);
}

std::optional<double> TableReader::optional_number(std::string_view key, const Range& range,
                                                   std::string_view unit) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  return read_number(*node, key, range, unit);
}

std::int64_t TableReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                                     std::int64_t max) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  std::string expected = "an integer";
  if (min != std::numeric_limits<std::int64_t>::min() && max != std::numeric_limits<std::int64_t>::max()) {
    expected += " in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  } else if (min != std::numeric_limits<std::int64_t>::min()) {
    expected += " >= " + std::to_string(min);
  } else if (max != std::numeric_limits<std::int64_t>::max()) {
    expected += " <= " + std::to_string(max);
  }
  const auto* i = node->as_integer();
  if (!i || i->get() < min || i->get() > max) {
    report(key, "expected " + expected + ", got " + describe_value(*node));
    return fallback;
  }
  return i->get();
}

std::optional<std::string> TableReader::optional_string(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (const auto* s = node->as_string()) return s->get();
  report(key, "expected a string, got " + describe_value(*node));
  return std::nullopt;
}

std::string TableReader::string(std::string_view key) {
  if (!has(key)) {
    report(key, "required key is missing; expected a string");
    return {};
  }
  return optional_string(key).value_or(std::string{});
}

std::string TableReader::string_or(std::string_view key, std::string_view fallback) {
  return optional_string(key).value_or(std::string(fallback));
}

std::optional<std::string> TableReader::optional_choice(std::string_view key,
                                                        std::span<const std::string_view> allowed) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const auto* s = node->as_string();
  if (s && std::find(allowed.begin(), allowed.end(), s->get()) != allowed.end()) return s->get();
  std::string message = "expected one of ";
  message += quoted_list(allowed) + ", got " + describe_value(*node);
  if (s) {
    const std::vector<std::string> candidates(allowed.begin(), allowed.end());
    message += common::did_you_mean(s->get(), candidates);
  }
  report(key, message);
  return std::nullopt;
}

std::string TableReader::choice_or(std::string_view key, std::span<const std::string_view> allowed,
                                   std::string_view fallback) {
  return optional_choice(key, allowed).value_or(std::string(fallback));
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (const auto* b = node->as_boolean()) return b->get();
  report(key, "expected true or false, got " + describe_value(*node));
  return fallback;
}

namespace {
std::string expect_vec3(const Range& range, std::string_view unit) {
  return "an array of 3 numbers" + std::string(range.describe().empty() ? "" : " ") + range.describe() +
         (unit.empty() ? "" : " ") + std::string(unit);
}
}  // namespace

model::Vec3 TableReader::vec3(std::string_view key, const Range& range, std::string_view unit) {
  if (!has(key)) {
    report(key, "required key is missing; expected " + expect_vec3(range, unit));
    return model::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return vec3_or(key, model::Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), range, unit);
}

model::Vec3 TableReader::vec3_or(std::string_view key, const model::Vec3& fallback, const Range& range,
                                 std::string_view unit) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const std::string expected = expect_vec3(range, unit);
  const auto* array = node->as_array();
  if (!array || array->size() != 3) {
    report(key, "expected " + expected + ", got " +
                    (array ? "an array of " + std::to_string(array->size()) + " elements"
                           : describe_value(*node)));
    return fallback;
  }
  model::Vec3 v = fallback;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = std::string(key) + "[" + std::to_string(i) + "]";
    double x = 0;
    if (const auto* in = element.as_integer()) {
      x = static_cast<double>(in->get());
    } else if (const auto* f = element.as_floating_point()) {
      x = without_negative_zero(f->get());
    } else {
      report_at(element, element_key,
                "expected " + expect_number(range, unit) + ", got " + describe_value(element));
      ok = false;
      continue;
    }
    if (!range.contains(x)) {
      report_at(element, element_key,
                "expected " + expect_number(range, unit) + ", got " + describe_value(element));
      ok = false;
      continue;
    }
    v[static_cast<Eigen::Index>(i)] = x;
  }
  return ok ? v : fallback;
}

TableReader TableReader::section(std::string_view key) {
  const toml::node* node = find(key);
  const std::string sub_path = key_path(key);
  if (!node) return TableReader(doc_, nullptr, sub_path, line_, column_);
  if (const auto* t = node->as_table()) {
    return TableReader(doc_, t, sub_path, to_u32(t->source().begin.line), to_u32(t->source().begin.column));
  }
  report(key, "expected a table, got " + describe_value(*node));
  return TableReader(doc_, nullptr, sub_path, line_, column_);
}

TableReader TableReader::table(std::string_view key) {
  if (!has(key)) report(key, "required table is missing");
  return section(key);
}

std::vector<TableReader> TableReader::array_of_tables(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* node = find(key);
  if (!node) return out;
  const auto* array = node->as_array();
  if (!array || !array->is_array_of_tables()) {
    report(key, "expected an array of tables ([[" + key_path(key) + "]]), got " + describe_value(*node));
    return out;
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto* t = array->get(i)->as_table();
    out.push_back(TableReader(doc_, t, key_path(key) + "[" + std::to_string(i) + "]",
                              to_u32(t->source().begin.line), to_u32(t->source().begin.column)));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// TomlDocument

TomlDocument::TomlDocument(std::unique_ptr<toml::table> root, std::string file)
    : root_(std::move(root)), diag_(std::make_unique<common::Diagnostics>(std::move(file))) {}

TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlDocument TomlDocument::parse_string(std::string_view text, const std::string& display_name) {
  try {
    auto table = std::make_unique<toml::table>(toml::parse(text, display_name));
    return TomlDocument(std::move(table), display_name);
  } catch (const toml::parse_error& e) {
    common::Diagnostics diag(display_name);
    diag.error(to_u32(e.source().begin.line), to_u32(e.source().begin.column),
               "syntax error: " + std::string(e.description()));
    diag.throw_if_any();
    throw;  // not reached: diag is not empty
  }
}

TomlDocument TomlDocument::parse_file(const std::filesystem::path& path) {
  return parse_string(common::read_text_file(path), path.string());
}

TableReader TomlDocument::root() {
  return TableReader(this, root_.get(), "", 1, 1);
}

void TomlDocument::check_unknown(const toml::table& table, const std::string& path) {
  const auto found = known_.find(&table);
  if (found == known_.end()) return;  // never read as a table (a type error was reported instead)
  const std::vector<std::string>& known = found->second;
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    const std::string full = path.empty() ? name : path + "." + name;
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string message = "key '" + full + "': unknown key";
      if (const std::string hint = common::did_you_mean(name, known); !hint.empty()) {
        message += hint;
      } else if (!known.empty()) {
        std::vector<std::string> sorted = known;
        std::sort(sorted.begin(), sorted.end());
        message += "; expected one of:";
        for (const auto& k : sorted) message += " " + k;
      }
      diag_->error(to_u32(key.source().begin.line), to_u32(key.source().begin.column), message);
      continue;
    }
    if (const auto* t = node.as_table()) {
      check_unknown(*t, full);
    } else if (const auto* a = node.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        if (const auto* et = a->get(i)->as_table()) check_unknown(*et, full + "[" + std::to_string(i) + "]");
      }
    }
  }
}

void TomlDocument::finish() {
  check_unknown(*root_, "");
  diag_->throw_if_any();
}

}  // namespace divesim::scenario
