#include "render/hud_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace divesim::render {
namespace {

constexpr std::pair<std::string_view, std::string_view> kGreek[] = {
    {"vartheta", "\xCF\x91"}, {"theta", "\xCE\xB8"},  {"gamma", "\xCE\xB3"},  {"Gamma", "\xCE\x93"},
    {"omega", "\xCF\x89"},    {"alpha", "\xCE\xB1"},  {"lambda", "\xCE\xBB"}, {"delta", "\xCE\xB4"},
    {"zeta", "\xCE\xB6"},     {"phi", "\xCF\x86"},    {"psi", "\xCF\x88"},    {"sigma", "\xCF\x83"},
    {"mu", "\xCE\xBC"},       {"epsilon", "\xCE\xB5"}};

// Long words, shortened the same way wherever they appear so a label fits the panel's column.
constexpr std::pair<std::string_view, std::string_view> kShort[] = {
    {"centroid", "centr"}, {"resolution", "res"}, {"prefilter", "pref"}, {"feedforward", "ff"},
    {"schedule", "sched"}, {"integral", "int"},   {"saturated", "sat"}};

// One '_'-separated token with a leading Greek name as its letter ("vartheta1" -> "ϑ1").
std::string token_text(std::string_view token) {
  for (const auto& [word, abbreviation] : kShort) {
    if (token == word) return std::string(abbreviation);
  }
  for (const auto& [word, letter] : kGreek) {
    if (token.substr(0, word.size()) == word) {
      const std::string_view rest = token.substr(word.size());
      if (rest.empty() || std::isdigit(static_cast<unsigned char>(rest[0])))
        return std::string(letter) + std::string(rest);
    }
  }
  return std::string(token);
}

std::string number_text(double v) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string with_unit(double v, const std::string& unit) {
  std::string u = unit == "deg" ? "\xC2\xB0" : unit;
  if (u.empty() || u == "-") return number_text(v);
  return number_text(v) + (u == "\xC2\xB0" ? "" : " ") + u;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// "outer.e_n" -> {"outer", "e_n"}; no prefix -> {"", name}.
std::pair<std::string, std::string> loop_and_name(const std::string& name) {
  for (const char* loop : {"outer", "inner"}) {
    const std::string prefix = std::string(loop) + ".";
    if (name.rfind(prefix, 0) == 0) return {loop, name.substr(prefix.size())};
  }
  return {"", name};
}

// "vartheta1[-]" -> {"vartheta1", "-"}.
std::pair<std::string, std::string> name_and_unit(const std::string& column) {
  const std::size_t open = column.rfind('[');
  if (open == std::string::npos || column.back() != ']') return {column, ""};
  return {column.substr(0, open), column.substr(open + 1, column.size() - open - 2)};
}

}  // namespace

std::string readable_name(std::string_view name) {
  std::vector<std::string_view> tokens;
  for (std::size_t start = 0;;) {
    const std::size_t end = name.find('_', start);
    tokens.push_back(
        name.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  // A trailing unit ("theta_max_deg") is the value's to show (8°).
  if (tokens.size() > 1 && tokens.back() == "deg") tokens.pop_back();
  bool hat = false;
  if (tokens.size() > 1 && tokens.front() == "hat") {
    hat = true;
    tokens.erase(tokens.begin());
  }
  std::string out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string_view t = tokens[i];
    if (i > 0 && t == "0") {
      out += "(0)";
    } else if (i > 0 && t == "dot") {
      out += "'";
    } else if (i > 0 && t == "tilde") {
      out += "~";
    } else {
      if (i > 0) out += '_';
      out += token_text(t);
    }
  }
  return hat ? out + "^" : out;
}

std::vector<HudRow> controller_rows(const telemetry::Telemetry& t, const telemetry::Sample& now) {
  struct Entry {
    std::string loop;
    HudRow row;
  };
  std::vector<Entry> gains, signals;
  std::map<std::string, std::size_t> per_loop;
  for (const auto& [name, value] : t.gains) {
    if (name.rfind("speed_hold.", 0) == 0 || contains(t.flags, name)) continue;
    const auto [loop, bare] = loop_and_name(name);
    // At most 9 gains: all from a single controller, 4 from a cascade's outer loop and 5 from its inner.
    if (++per_loop[loop] > (loop.empty() ? 9u : loop == "outer" ? 4u : 5u)) continue;
    const auto unit = t.gain_units.find(name);
    gains.push_back(
        {loop,
         {readable_name(bare), with_unit(value, unit == t.gain_units.end() ? "" : unit->second), "", true}});
  }
  // The declared explaining signals first, then the others, never a flag or the speed hold's.
  std::vector<std::size_t> order;
  for (const auto& name : t.explaining_signals) {
    const auto it = std::find(t.signal_names.begin(), t.signal_names.end(), name);
    if (it != t.signal_names.end()) order.push_back(static_cast<std::size_t>(it - t.signal_names.begin()));
  }
  for (std::size_t k = 0; k < t.signal_names.size(); ++k) {
    if (!contains(t.explaining_signals, t.signal_names[k])) order.push_back(k);
  }
  for (std::size_t k : order) {
    if (signals.size() >= 7) break;
    if (k >= now.signals.size()) continue;
    const auto [name, unit] = name_and_unit(t.signal_names[k]);
    if (name.rfind("speed_hold.", 0) == 0 || contains(t.flags, name)) continue;
    if (name.find("fire_") != std::string::npos || name.find("act_") != std::string::npos) continue;
    const auto [loop, bare] = loop_and_name(name);
    signals.push_back({loop, {readable_name(bare), with_unit(now.signals[k], unit), ""}});
  }
  std::vector<HudRow> rows;
  // A cascade's rows under their loop's heading: gains and signals of the outer loop, then the inner.
  for (const char* loop : {"", "outer", "inner"}) {
    bool headed = std::string(loop).empty();
    for (const auto* group : {&gains, &signals}) {
      for (const Entry& e : *group) {
        if (e.loop != loop) continue;
        if (!headed) {
          rows.push_back({std::string(loop) + " loop", "", ""});
          headed = true;
        }
        rows.push_back(e.row);
      }
    }
  }
  if (rows.empty()) rows.push_back({"no gains or signals recorded", "", ""});
  return rows;
}

std::string fit_text(const std::string& text, float width, const TextWidth& measure) {
  if (measure(text) <= width) return text;
  const std::string ellipsis = "\xE2\x80\xA6";
  std::string cut = text;
  while (!cut.empty() && measure(cut + ellipsis) > width) {
    // One whole UTF-8 character: its continuation bytes, then its lead byte.
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0U) == 0x80U) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
  }
  return cut + ellipsis;
}

}  // namespace divesim::render
