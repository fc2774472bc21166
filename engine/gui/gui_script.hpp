// The --script file that drives the GUI without a person (tests, demos, benchmarks): one action per
// line, each at a simulation time, e.g.
//
//   at 0   set inner.gamma 0.8        # a controller parameter (registry name)
//   at 5   set reference.depth 15     # also reference.speed [m/s], reference.pitch_deg [deg]
//   at 8   screenshot shot.png        # paths are relative to the script's directory
//   at 10  quit
//
// An action is due when the simulation has reached its time; while the simulation is paused or
// finished the next action is due at once, so a script always runs to its end. Times must not
// decrease. The full list of verbs is in docs/gui.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace divesim::gui {

enum class Verb {
  set,         // NAME VALUE
  controller,  // NAME
  pause,
  resume,
  step,  // [N] control ticks (while paused)
  reset,
  speed,        // realtime | max | FACTOR
  camera,       // chase | side | orbit | fixed
  orbit,        // YAW_DEG PITCH_DEG: turn the view as a mouse drag would
  zoom,         // FACTOR (> 1 moves closer)
  environment,  // on | off
  sensors,      // on | off
  click,        // X Y: a left click injected through ImGui's input (window pixels)
  screenshot,   // FILE.png
  save,         // FILE.toml: the scenario as tuned
  record,       // FILE.csv: the session's telemetry
  video,        // FILE.mp4: the session rendered like `divesim render`
  quit,
};

struct ScriptAction {
  double t = 0.0;  // simulation time [s]
  Verb verb = Verb::quit;
  std::vector<std::string> args;
  std::size_t line = 0;  // for messages
};

struct Script {
  std::vector<ScriptAction> actions;
  std::filesystem::path base_dir;  // relative file names resolve here
  std::filesystem::path resolve(const std::string& file) const;
};

// Throws sim::InputError listing every bad line as file:line: message.
Script parse_script(std::string_view text, const std::string& display_name,
                    const std::filesystem::path& base_dir);
Script load_script(const std::filesystem::path& file);

// Walks a script in order: which action is due at a given state of the run.
class ScriptRunner {
 public:
  explicit ScriptRunner(Script script) : script_(std::move(script)) {}
  // The next action if it is due now (time reached, or the run is not advancing); nullptr otherwise.
  const ScriptAction* due(double sim_time, bool advancing) const;
  void pop() { ++next_; }
  bool finished() const { return next_ >= script_.actions.size(); }
  const Script& script() const { return script_; }

 private:
  Script script_;
  std::size_t next_ = 0;
};

}  // namespace divesim::gui
