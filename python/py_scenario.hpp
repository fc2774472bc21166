// A scenario as Python edits it (docs/python.md, "Scenarios"): the parsed scenario::Scenario that runs,
// and the TOML it was parsed from. Every edit changes the TOML, in the file's own keys and units, and
// parses it again with scenario::parse_scenario, so an edited scenario is checked by the same code,
// with the same messages, as a file (a bad value raises ValueError naming the key).
#pragma once

#include <pybind11/pybind11.h>

#include <filesystem>
#include <string>

#include "scenario/scenario.hpp"

namespace divesim::python {

namespace py = pybind11;

class ScenarioHandle {
 public:
  // A file, or the name of a shipped scenario (as `divesim run NAME`); ValueError on bad input.
  static ScenarioHandle load(const std::string& name_or_path);
  // TOML text; base_dir resolves the relative paths it names (vehicle file, rule base).
  static ScenarioHandle from_toml(const std::string& text, const std::filesystem::path& base_dir);

  const scenario::Scenario& scenario() const { return scenario_; }
  // The value at a dotted key ("control.params.k_z", "reference.depth.0.depth_m"); KeyError if absent.
  py::object get(const std::string& key) const;
  // Sets the key (tables created as needed) and parses again; ValueError, the scenario unchanged,
  // when the result is not a valid scenario.
  void set(const std::string& key, const py::handle& value);
  // Removes the key (KeyError if absent) and parses again.
  void unset(const std::string& key);
  bool contains(const std::string& key) const;
  // The resolved scenario (scenario::scenario_to_toml): reloads to the same scenario, and run.
  std::string to_toml() const;

 private:
  ScenarioHandle(scenario::Scenario parsed, std::filesystem::path base_dir);
  void reparse(const std::string& text);

  scenario::Scenario scenario_;
  std::string text_;  // the TOML edits apply to: resolved on load, then as edited
  std::filesystem::path base_dir_;
};

void bind_scenario(py::module_& m);

}  // namespace divesim::python
