#include "gui/gui_script.hpp"

#include <array>
#include <charconv>
#include <sstream>
#include <utility>

#include "common/input_error.hpp"
#include "common/paths.hpp"
#include "common/text_file.hpp"

namespace divesim::gui {
namespace {

struct VerbSpec {
  std::string_view name;
  Verb verb;
  std::size_t min_args, max_args;
};

constexpr std::array<VerbSpec, 18> kVerbs{{
    {"set", Verb::set, 2, 2},
    {"controller", Verb::controller, 1, 1},
    {"pause", Verb::pause, 0, 0},
    {"resume", Verb::resume, 0, 0},
    {"step", Verb::step, 0, 1},
    {"reset", Verb::reset, 0, 0},
    {"speed", Verb::speed, 1, 1},
    {"camera", Verb::camera, 1, 1},
    {"orbit", Verb::orbit, 2, 2},
    {"zoom", Verb::zoom, 1, 1},
    {"environment", Verb::environment, 1, 1},
    {"sensors", Verb::sensors, 1, 1},
    {"click", Verb::click, 2, 2},
    {"screenshot", Verb::screenshot, 1, 1},
    {"save", Verb::save, 1, 1},
    {"record", Verb::record, 1, 1},
    {"video", Verb::video, 1, 1},
    {"quit", Verb::quit, 0, 0},
}};

bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

// The arguments each verb expects beyond their count: numbers where numbers go, known words.
std::string check_arguments(Verb verb, const std::vector<std::string>& args) {
  double x = 0.0;
  auto number_at = [&](std::size_t i) { return parse_number(args[i], x); };
  switch (verb) {
    case Verb::set:
      return number_at(1) ? "" : "expected a number after the name, got '" + args[1] + "'";
    case Verb::step:
      return args.empty() || (number_at(0) && x >= 1 && x == static_cast<double>(static_cast<long>(x)))
                 ? ""
                 : "expected a whole number of control ticks >= 1";
    case Verb::speed:
      return args[0] == "realtime" || args[0] == "max" || (number_at(0) && x > 0)
                 ? ""
                 : "expected realtime, max or a factor > 0, got '" + args[0] + "'";
    case Verb::camera:
      return args[0] == "chase" || args[0] == "side" || args[0] == "orbit" || args[0] == "fixed"
                 ? ""
                 : "expected chase, side, orbit or fixed, got '" + args[0] + "'";
    case Verb::orbit:
    case Verb::click:
      return number_at(0) && number_at(1) ? "" : "expected two numbers";
    case Verb::zoom:
      return number_at(0) && x > 0 ? "" : "expected a factor > 0";
    case Verb::environment:
    case Verb::sensors:
      return args[0] == "on" || args[0] == "off" ? "" : "expected on or off, got '" + args[0] + "'";
    default:
      return "";
  }
}

}  // namespace

std::filesystem::path Script::resolve(const std::string& file) const {
  return common::path_relative_to(base_dir, file);
}

Script parse_script(std::string_view text, const std::string& display_name,
                    const std::filesystem::path& base_dir) {
  Script script;
  script.base_dir = base_dir;
  std::vector<std::string> errors;
  std::istringstream in{std::string(text)};
  std::string raw;
  std::size_t line_no = 0;
  double previous_t = 0.0;
  while (std::getline(in, raw)) {
    ++line_no;
    const auto hash = raw.find('#');
    std::istringstream words(hash == std::string::npos ? raw : raw.substr(0, hash));
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    const std::string where = display_name + ":" + std::to_string(line_no) + ": ";
    ScriptAction a;
    a.line = line_no;
    if (w.size() < 3 || w[0] != "at" || !parse_number(w[1], a.t) || !(a.t >= 0.0)) {
      errors.push_back(where + "expected 'at TIME_S VERB [ARGS]' with TIME_S >= 0");
      continue;
    }
    if (a.t < previous_t) {
      errors.push_back(where + "time " + w[1] + " s is before the previous action's");
      continue;
    }
    previous_t = a.t;  // ordered against every line with a readable time, even one refused below
    const VerbSpec* spec = nullptr;
    for (const auto& v : kVerbs)
      if (v.name == w[2]) spec = &v;
    if (spec == nullptr) {
      errors.push_back(where + "unknown action '" + w[2] + "'");
      continue;
    }
    a.verb = spec->verb;
    a.args.assign(w.begin() + 3, w.end());
    if (a.args.size() < spec->min_args || a.args.size() > spec->max_args) {
      errors.push_back(where + "'" + std::string(spec->name) + "' takes " + std::to_string(spec->min_args) +
                       (spec->max_args != spec->min_args ? "-" + std::to_string(spec->max_args) : "") +
                       " argument(s), got " + std::to_string(a.args.size()));
      continue;
    }
    if (const std::string why = check_arguments(a.verb, a.args); !why.empty()) {
      errors.push_back(where + std::string(spec->name) + ": " + why);
      continue;
    }
    script.actions.push_back(std::move(a));
  }
  if (!errors.empty()) throw common::InputError(errors);
  return script;
}

Script load_script(const std::filesystem::path& file) {
  return parse_script(common::read_text_file(file), file.string(), file.parent_path());
}

const ScriptAction* ScriptRunner::due(double sim_time, bool advancing) const {
  if (finished()) return nullptr;
  const ScriptAction& a = script_.actions[next_];
  // Within a microsecond: action times are written in decimals, sim times are tick * period.
  return !advancing || sim_time >= a.t - 1e-9 ? &a : nullptr;
}

}  // namespace divesim::gui
