// A control::Controller written in Python (docs/python.md, "Controllers in Python"): the object's
// update(m, ref, fb, dt) is called at the control rate with the very Measurement, Reference and
// ActuatorFeedback a registered controller gets (engine/control/controller.hpp), from the simulation
// loop, with the GIL taken for the call only. Its parameters go through a control::ParameterTable
// (the same range checks and messages as a C++ controller's) and are mirrored into the object's
// attributes; its signals are read after every update and reset and land in the telemetry.
//
// What the Python object must have (divesim.Controller gives defaults for all but update):
//   name: str                         recorded as the telemetry's controller
//   role: "depth" | "pitch"           which reference it follows (control::ControllerRole)
//   parameters: [divesim.Param]       name, unit, description, min, max, kind ("real", "integer", "flag")
//   signals: [divesim.Signal]         name, unit, description
//   reset(), update(m, ref, fb, dt) -> stern [rad] | (stern, theta_cmd) | Output, signal_values() -> [float]
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "control/parameter_table.hpp"
#include "control/registry.hpp"

namespace divesim::python {

namespace py = pybind11;

// A Python exception raised by a Python controller, with the simulation time it was raised at in the
// message; the simulation loop does not catch it, so it stops the run where it was raised.
class ControllerRaised : public std::runtime_error {
 public:
  ControllerRaised(const std::string& message, py::error_already_set error)
      : std::runtime_error(message), error_(std::move(error)) {}
  const py::error_already_set& error() const { return error_; }

 private:
  py::error_already_set error_;
};

class PyController final : public control::Controller {
 public:
  // Reads the declarations once; throws py::value_error (a ValueError) for a malformed declaration.
  // The GIL must be held.
  explicit PyController(py::object controller);
  ~PyController() override;

  control::ControllerRole role() const { return role_; }
  const py::object& object() const { return object_; }

  std::string_view name() const override { return name_; }
  void reset() override;
  control::Output update(const control::Measurement& m, const control::Reference& ref,
                         const control::ActuatorFeedback& fb, double dt) override;
  std::vector<control::ParamInfo> parameters() const override { return table_.infos(); }
  double get(std::string_view param) const override;
  void set(std::string_view param, double value) override;
  std::vector<control::SignalInfo> signals() const override { return signals_; }
  void signal_values(std::span<double> out) const override;

 private:
  [[noreturn]] void raised(py::error_already_set& e, const std::string& where) const;
  void read_signals(double t);

  py::object object_;
  py::object update_, reset_, signal_values_;
  std::string name_;
  control::ControllerRole role_ = control::ControllerRole::Depth;
  std::vector<double> values_;  // the parameters' C++ side, bound to table_ (never reallocated)
  control::ParameterTable table_;
  std::vector<control::SignalInfo> signals_;
  std::vector<double> signal_values_now_;
  // What update() passes: the same three Python-owned objects every call, refilled through these.
  py::object m_obj_, ref_obj_, fb_obj_;
  control::Measurement* m_ = nullptr;
  control::Reference* ref_ = nullptr;
  control::ActuatorFeedback* fb_ = nullptr;
};

// Binds Measurement, Reference, ActuatorFeedback, Output, ParamInfo and SignalInfo.
void bind_controller_types(py::module_& m);

}  // namespace divesim::python
