#include "telemetry/telemetry_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "common/text_file.hpp"

namespace divesim::telemetry {
namespace {

constexpr std::string_view kMagic = "# divesim telemetry 1";

using Column = SampleColumn;

constexpr Column kColumns[] = {
    {"t_s", &Sample::t},
    {"x_m", &Sample::x},
    {"y_m", &Sample::y},
    {"z_m", &Sample::z},
    {"roll_rad", &Sample::roll},
    {"pitch_rad", &Sample::pitch},
    {"yaw_rad", &Sample::yaw},
    {"u_m_s", &Sample::u},
    {"v_m_s", &Sample::v},
    {"w_m_s", &Sample::w},
    {"p_rad_s", &Sample::p},
    {"q_rad_s", &Sample::q},
    {"r_rad_s", &Sample::r},
    {"stern_cmd_rad", &Sample::stern_cmd},
    {"stern_rad", &Sample::stern},
    {"rudder_cmd_rad", &Sample::rudder_cmd},
    {"rudder_rad", &Sample::rudder},
    {"thrust_cmd_N", &Sample::thrust_cmd},
    {"thrust_N", &Sample::thrust},
    {"depth_ref_m", &Sample::depth_ref},
    {"pitch_cmd_rad", &Sample::pitch_cmd},
    {"speed_ref_m_s", &Sample::speed_ref},
};
constexpr std::size_t kFixed = sizeof kColumns / sizeof kColumns[0];

constexpr Column kPropellerColumns[] = {
    {"propeller_cmd_rpm", &Sample::propeller_rpm_cmd},
    {"propeller_rpm", &Sample::propeller_rpm},
};
constexpr std::size_t kPropeller = sizeof kPropellerColumns / sizeof kPropellerColumns[0];

bool is_column_name(std::string_view name) {
  const auto named = [&](const Column& k) { return name == k.name; };
  return std::any_of(std::begin(kColumns), std::end(kColumns), named) ||
         std::any_of(std::begin(kPropellerColumns), std::end(kPropellerColumns), named);
}

bool writable_text(std::string_view s) {
  return s.find_first_of("\n\r") == std::string_view::npos;
}

bool writable_name(std::string_view s) {
  return !s.empty() && s.find_first_of(",\"\n\r") == std::string_view::npos && s.front() != '#' &&
         s.front() != ' ' && s.back() != ' ';
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("telemetry: cannot write " + what + " unambiguously to CSV");
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string_view::npos ? line.npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

std::uint32_t u32(std::size_t v) {
  return static_cast<std::uint32_t>(v);
}

// Below this many rows a second thread costs more than it saves.
constexpr std::size_t kRowsWorthAThread = 2000;

// The text of the last value written in one column. Most columns of a run repeat their previous
// row (a depth-only dive leaves y, roll, yaw, the rudder and most rule firings unchanged), and the
// text of a double depends on its bits alone, so a repeat copies the text instead of formatting it.
class ColumnMemo {
 public:
  void append(std::string& text, double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (!known_ || bits != bits_) {
      scratch_.clear();
      common::append_number(scratch_, v);
      bits_ = bits;
      known_ = true;
    }
    text += scratch_;
  }

 private:
  std::uint64_t bits_ = 0;
  bool known_ = false;
  std::string scratch_;
};

// Appends rows [begin, end) of t to text; with out set, writes text to it in blocks as it grows
// (no string per value, no stream call per row) and leaves the last block written too.
void append_rows(const Telemetry& t, std::size_t begin, std::size_t end, std::string& text,
                 std::ostream* out) {
  constexpr std::size_t kBlock = 1 << 16;
  text.reserve(out ? kBlock + 4096 : (end - begin) * 12 * (kFixed + t.signal_names.size()));
  std::vector<ColumnMemo> memo(kFixed + kPropeller + t.signal_names.size());
  for (std::size_t row = begin; row < end; ++row) {
    const Sample& s = t.samples[row];
    ColumnMemo* column = memo.data();
    for (std::size_t i = 0; i < kFixed; ++i) {
      if (i) text += ',';
      (column++)->append(text, s.*(kColumns[i].member));
    }
    if (t.propeller) {
      for (const auto& c : kPropellerColumns) {
        text += ',';
        (column++)->append(text, s.*(c.member));
      }
    }
    for (const double v : s.signals) {
      text += ',';
      (column++)->append(text, v);
    }
    text += '\n';
    if (out && text.size() >= kBlock) {
      out->write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  if (out) {
    out->write(text.data(), static_cast<std::streamsize>(text.size()));
    text.clear();
  }
}

}  // namespace

std::span<const SampleColumn> telemetry_sample_columns() {
  return kColumns;
}

std::span<const SampleColumn> telemetry_sample_propeller_columns() {
  return kPropellerColumns;
}

const std::vector<std::string>& telemetry_fixed_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : kColumns) n.emplace_back(c.name);
    return n;
  }();
  return names;
}

const std::vector<std::string>& telemetry_propeller_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : kPropellerColumns) n.emplace_back(c.name);
    return n;
  }();
  return names;
}

void write_telemetry_csv(const Telemetry& t, std::ostream& out) {
  require(writable_text(t.scenario), "scenario name '" + t.scenario + "'");
  require(writable_text(t.controller), "controller name '" + t.controller + "'");
  require(writable_text(t.stop_reason), "stop reason");
  const auto& fixed = telemetry_fixed_columns();
  for (const auto& name : t.signal_names) {
    require(writable_name(name) && std::find(fixed.begin(), fixed.end(), name) == fixed.end() &&
                !is_column_name(name),
            "signal name '" + name + "'");
  }
  std::string text;
  text += std::string(kMagic) + "\n";
  text += "# scenario: " + t.scenario + "\n";
  text += "# controller: " + t.controller + "\n";
  for (const auto& [name, value] : t.gains) {
    require(writable_name(name) && name.find(':') == std::string::npos, "gain name '" + name + "'");
    text += "# gain " + name + ": " + common::format_number(value) + "\n";
  }
  text += std::string("# complete: ") + (t.complete ? "true" : "false") + "\n";
  if (!t.complete) text += "# stop_reason: " + t.stop_reason + "\n";
  for (std::size_t i = 0; i < kFixed; ++i) {
    if (i) text += ',';
    text += kColumns[i].name;
  }
  if (t.propeller)
    for (const auto& c : kPropellerColumns) text += std::string(",") + c.name;
  for (const auto& name : t.signal_names) text += "," + name;
  text += "\n";
  out << text;

  for (const Sample& s : t.samples) {
    if (s.signals.size() != t.signal_names.size()) {
      throw std::invalid_argument("telemetry: a sample at t = " + common::format_number(s.t) + " has " +
                                  std::to_string(s.signals.size()) + " signal values for " +
                                  std::to_string(t.signal_names.size()) + " signal names");
    }
  }
  // Formatting the numbers is most of the writer's time: a long run's second half is formatted on
  // another core while this thread formats and writes the first. The bytes are the same either way.
  const std::size_t rows = t.samples.size();
  const bool split = rows >= kRowsWorthAThread && std::thread::hardware_concurrency() > 1;
  const std::size_t half = split ? rows / 2 : rows;
  std::string second_half;
  std::thread worker;
  if (split) worker = std::thread([&] { append_rows(t, half, rows, second_half, nullptr); });
  try {
    std::string block;
    append_rows(t, 0, half, block, &out);
  } catch (...) {
    if (worker.joinable()) worker.join();
    throw;
  }
  if (worker.joinable()) {
    worker.join();
    out.write(second_half.data(), static_cast<std::streamsize>(second_half.size()));
  }
}

void write_telemetry_csv(const Telemetry& telemetry, const std::filesystem::path& path) {
  common::AtomicFile file(path);
  write_telemetry_csv(telemetry, file.stream());
  file.commit();
}

Telemetry parse_telemetry_csv(std::string_view text, const std::string& display_name) {
  common::Diagnostics diag(display_name);
  Telemetry t;
  // Collect a screenful, not one error per row of a wrong file.
  constexpr std::size_t kGiveUp = 50;

  std::vector<std::string_view> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();  // the final newline
  for (auto& l : lines) {
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  }
  std::size_t i = 0;
  if (lines.empty() || lines[0] != kMagic) {
    diag.error(1, 1, "expected the first line \"" + std::string(kMagic) + "\" of a DiveSim telemetry file");
    diag.throw_if_any();
  }
  bool saw_complete = false;
  for (i = 1; i < lines.size() && !lines[i].empty() && lines[i].front() == '#'; ++i) {
    const std::string_view meta = lines[i].substr(1);
    const std::size_t colon = meta.find(": ");
    const std::uint32_t line_no = u32(i + 1);
    if (meta.empty() || meta.front() != ' ' || colon == std::string_view::npos) {
      diag.error(line_no, 1, "expected a metadata line \"# key: value\"");
      continue;
    }
    const std::string key(meta.substr(1, colon - 1));
    const std::string value(meta.substr(colon + 2));
    // Only what write_telemetry_csv can write back unchanged is accepted (found by fuzz_telemetry).
    if (value.find('\r') != std::string::npos) {
      diag.error(line_no, u32(colon + 4),
                 "metadata '" + key + "': expected a value on one line, got a carriage return in it");
      continue;
    }
    if (key == "scenario") {
      t.scenario = value;
    } else if (key == "controller") {
      t.controller = value;
    } else if (key.rfind("gain ", 0) == 0) {
      const auto v = common::parse_number(value);
      if (!v)
        diag.error(line_no, u32(colon + 4), "metadata '" + key + "': expected a number, got '" + value + "'");
      const std::string name = key.substr(5);
      if (!writable_name(name) || name.find(':') != std::string::npos) {
        diag.error(line_no, 3,
                   "metadata '" + key +
                       "': expected a gain name without ',', '\"', ':' or line breaks, "
                       "not starting with '#' or a space");
      }
      t.gains[name] = v.value_or(0.0);
    } else if (key == "complete") {
      if (value != "true" && value != "false") {
        diag.error(line_no, u32(colon + 4),
                   "metadata 'complete': expected true or false, got '" + value + "'");
      }
      t.complete = value == "true";
      saw_complete = true;
    } else if (key == "stop_reason") {
      t.stop_reason = value;
    } else {
      diag.error(line_no, 3,
                 "unknown metadata key '" + key +
                     "'; expected scenario, controller, gain <name>, complete or stop_reason");
    }
  }
  if (!saw_complete) diag.error(u32(i + 1), 1, "metadata 'complete' is missing");
  if (i >= lines.size()) {
    diag.error(u32(i + 1), 1, "expected the column header line after the metadata");
    diag.throw_if_any();
  }

  // Header: the fixed columns in order, then the signals.
  const std::uint32_t header_line = u32(i + 1);
  const std::vector<std::string_view> header = split(lines[i], ',');
  // The propeller columns follow the fixed ones, both or neither.
  t.propeller = header.size() >= kFixed + kPropeller && header[kFixed] == kPropellerColumns[0].name;
  const std::size_t known = kFixed + (t.propeller ? kPropeller : 0);
  std::size_t column_pos = 1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (c >= kFixed && c < known) {
      if (header[c] != kPropellerColumns[c - kFixed].name) {
        diag.error(header_line, u32(column_pos),
                   "header column " + std::to_string(c + 1) + ": expected '" +
                       kPropellerColumns[c - kFixed].name + "' after '" + kPropellerColumns[0].name +
                       "', got '" + std::string(header[c]) + "'");
      }
    } else if (c < kFixed) {
      if (header[c] != kColumns[c].name) {
        diag.error(header_line, u32(column_pos),
                   "header column " + std::to_string(c + 1) + ": expected '" + kColumns[c].name + "', got '" +
                       std::string(header[c]) + "'");
      }
    } else if (!writable_name(header[c])) {
      diag.error(header_line, u32(column_pos),
                 "header column " + std::to_string(c + 1) + ": expected a signal name, got '" +
                     std::string(header[c]) + "'");
    } else if (is_column_name(header[c])) {
      // Found by fuzz_telemetry: the writer refuses such a signal, so the reader must too.
      diag.error(header_line, u32(column_pos),
                 "header column " + std::to_string(c + 1) + ": '" + std::string(header[c]) +
                     "' is one of the fixed columns; a signal needs a name of its own");
    } else {
      t.signal_names.emplace_back(header[c]);
    }
    column_pos += header[c].size() + 1;
  }
  if (header.size() < kFixed) {
    diag.error(header_line, u32(lines[i].size() + 1),
               "header: expected at least the " + std::to_string(kFixed) + " fixed columns, got " +
                   std::to_string(header.size()));
  }
  diag.throw_if_any();  // rows cannot be read against a wrong header

  const std::size_t width = header.size();
  double previous_t = -std::numeric_limits<double>::infinity();
  for (++i; i < lines.size() && diag.count() < kGiveUp; ++i) {
    const std::uint32_t line_no = u32(i + 1);
    const std::vector<std::string_view> fields = split(lines[i], ',');
    if (fields.size() != width) {
      diag.error(line_no, 1,
                 "expected " + std::to_string(width) + " fields as in the header, got " +
                     std::to_string(fields.size()));
      continue;
    }
    Sample s;
    s.signals.resize(width > known ? width - known : 0);
    std::size_t pos = 1;
    bool time_read = false;
    for (std::size_t c = 0; c < width; ++c) {
      const auto v = common::parse_number(fields[c]);
      if (c == 0) time_read = v.has_value();
      if (!v) {
        diag.error(line_no, u32(pos),
                   "column '" + std::string(header[c]) + "': expected a number, got '" +
                       std::string(fields[c]) + "'");
      } else if (c < kFixed) {
        s.*(kColumns[c].member) = *v;
      } else if (c < known) {
        s.*(kPropellerColumns[c - kFixed].member) = *v;
      } else {
        s.signals[c - known] = *v;
      }
      pos += fields[c].size() + 1;
    }
    if (time_read && !(std::isfinite(s.t) && s.t > previous_t)) {
      diag.error(line_no, 1,
                 "column 't_s': expected a finite time after the previous row's " +
                     common::format_number(previous_t) + " s, got " + common::format_number(s.t));
    }
    previous_t = s.t;
    t.samples.push_back(std::move(s));
  }
  diag.throw_if_any();
  return t;
}

Telemetry read_telemetry_csv(const std::filesystem::path& path) {
  return parse_telemetry_csv(common::read_text_file(path), path.string());
}

}  // namespace divesim::telemetry
