#include "py_controller.hpp"

#include <pybind11/stl.h>

#include <cmath>

#include "common/number_format.hpp"

namespace divesim::python {
namespace {

control::ParamKind kind_of(const std::string& kind, const std::string& param) {
  if (kind == "real") return control::ParamKind::Real;
  if (kind == "integer") return control::ParamKind::Integer;
  if (kind == "flag") return control::ParamKind::Flag;
  throw py::value_error("parameter '" + param + "': kind must be \"real\", \"integer\" or \"flag\", got \"" +
                        kind + "\"");
}

std::string text_attr(const py::handle& o, const char* name, const std::string& fallback = "") {
  return py::hasattr(o, name) ? py::str(o.attr(name)).cast<std::string>() : fallback;
}

std::string describe_error(const py::error_already_set& e) {
  py::gil_scoped_acquire gil;
  return py::str(e.type().attr("__name__")).cast<std::string>() + ": " +
         py::str(e.value()).cast<std::string>();
}

}  // namespace

PyController::PyController(py::object controller)
    : object_(std::move(controller)),
      name_(text_attr(object_, "name", py::str(py::type::of(object_).attr("__name__")).cast<std::string>())),
      table_(name_) {
  if (!py::hasattr(object_, "update"))
    throw py::value_error("a Python controller needs an update(m, ref, fb, dt) method");
  update_ = object_.attr("update");
  if (py::hasattr(object_, "reset")) reset_ = object_.attr("reset");
  const std::string role = text_attr(object_, "role", "depth");
  if (role == "depth") {
    role_ = control::ControllerRole::Depth;
  } else if (role == "pitch") {
    role_ = control::ControllerRole::Pitch;
  } else {
    throw py::value_error("controller '" + name_ + "': role must be \"depth\" or \"pitch\", got \"" + role +
                          "\"");
  }
  const py::list params =
      py::hasattr(object_, "parameters") ? py::list(object_.attr("parameters")) : py::list();
  values_.reserve(params.size());  // table_ keeps pointers into values_
  for (const py::handle p : params) {
    const std::string name = text_attr(p, "name");
    if (name.empty()) throw py::value_error("controller '" + name_ + "': a parameter without a name");
    const double min = p.attr("min").cast<double>(), max = p.attr("max").cast<double>();
    values_.push_back(min);
    table_.add(name, text_attr(p, "unit"), text_attr(p, "description"), min, max, &values_.back(),
               kind_of(text_attr(p, "kind", "real"), name));
    if (!py::hasattr(object_, name.c_str()))
      throw py::value_error("controller '" + name_ + "': parameter '" + name +
                            "' has no attribute of that name");
    try {
      set(name, object_.attr(name.c_str()).cast<double>());
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }
  const py::list signals = py::hasattr(object_, "signals") ? py::list(object_.attr("signals")) : py::list();
  for (const py::handle s : signals)
    signals_.push_back({text_attr(s, "name"), text_attr(s, "unit", "-"), text_attr(s, "description")});
  signal_values_now_.assign(signals_.size(), 0.0);
  if (!signals_.empty()) {
    if (!py::hasattr(object_, "signal_values"))
      throw py::value_error("controller '" + name_ + "' declares signals but has no signal_values() method");
    signal_values_ = object_.attr("signal_values");
  }
  // Python owns the three argument objects; the controller writes into them through these pointers.
  m_obj_ = py::cast(control::Measurement{});
  ref_obj_ = py::cast(control::Reference{});
  fb_obj_ = py::cast(control::ActuatorFeedback{});
  m_ = m_obj_.cast<control::Measurement*>();
  ref_ = ref_obj_.cast<control::Reference*>();
  fb_ = fb_obj_.cast<control::ActuatorFeedback*>();
}

PyController::~PyController() {
  py::gil_scoped_acquire gil;
  m_obj_ = ref_obj_ = fb_obj_ = py::object();
  update_ = reset_ = signal_values_ = py::object();
  object_ = py::object();
}

void PyController::raised(py::error_already_set& e, const std::string& where) const {
  throw ControllerRaised("the Python controller '" + name_ + "' raised " + where + ": " + describe_error(e),
                         e);
}

void PyController::read_signals(double t) {
  if (signals_.empty()) return;
  const auto where = [t] { return "in signal_values() at t = " + common::format_number(t) + " s"; };
  // The C API directly: this runs at every control tick.
  PyObject* values = PyObject_CallNoArgs(signal_values_.ptr());
  if (values == nullptr) {
    py::error_already_set e;
    raised(e, where());
  }
  PyObject* fast = PySequence_Fast(values, "signal_values() must return a sequence of numbers");
  Py_DECREF(values);
  if (fast == nullptr) {
    py::error_already_set e;
    raised(e, where());
  }
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
  if (static_cast<std::size_t>(n) != signals_.size()) {
    Py_DECREF(fast);
    PyErr_SetString(PyExc_ValueError, ("signal_values() returned " + std::to_string(n) + " values for the " +
                                       std::to_string(signals_.size()) + " signals")
                                          .c_str());
    py::error_already_set e;
    raised(e, where());
  }
  PyObject** items = PySequence_Fast_ITEMS(fast);
  for (Py_ssize_t i = 0; i < n; ++i) {
    const double v = PyFloat_AsDouble(items[i]);
    if (v == -1.0 && PyErr_Occurred()) {
      Py_DECREF(fast);
      py::error_already_set e;
      raised(e, where());
    }
    signal_values_now_[static_cast<std::size_t>(i)] = v;
  }
  Py_DECREF(fast);
}

void PyController::reset() {
  py::gil_scoped_acquire gil;
  try {
    if (reset_) reset_();
  } catch (py::error_already_set& e) {
    raised(e, "in reset()");
  }
  read_signals(0.0);
}

control::Output PyController::update(const control::Measurement& m, const control::Reference& ref,
                                     const control::ActuatorFeedback& fb, double dt) {
  py::gil_scoped_acquire gil;
  *m_ = m;
  *ref_ = ref;
  *fb_ = fb;
  const auto when = [&m] { return "at t = " + common::format_number(m.t) + " s"; };
  // The C API directly (vectorcall, no argument tuple): this runs at every control tick.
  PyObject* step = PyFloat_FromDouble(dt);
  PyObject* args[] = {m_obj_.ptr(), ref_obj_.ptr(), fb_obj_.ptr(), step};
  PyObject* result = PyObject_Vectorcall(update_.ptr(), args, 4, nullptr);
  Py_DECREF(step);
  if (result == nullptr) {
    py::error_already_set e;
    raised(e, when());
  }
  const py::object r = py::reinterpret_steal<py::object>(result);
  control::Output out;
  if (PyFloat_CheckExact(result)) {
    out.stern = PyFloat_AS_DOUBLE(result);
  } else if (PyTuple_CheckExact(result) && PyTuple_GET_SIZE(result) == 2 &&
             PyFloat_CheckExact(PyTuple_GET_ITEM(result, 0)) &&
             PyFloat_CheckExact(PyTuple_GET_ITEM(result, 1))) {
    out.stern = PyFloat_AS_DOUBLE(PyTuple_GET_ITEM(result, 0));
    out.theta_cmd = PyFloat_AS_DOUBLE(PyTuple_GET_ITEM(result, 1));
  } else {
    try {
      if (PyFloat_Check(result) || PyLong_Check(result)) {
        out.stern = r.cast<double>();
      } else if (py::isinstance<control::Output>(r)) {
        out = r.cast<control::Output>();
      } else if (py::isinstance<py::tuple>(r) && py::len(r) == 2) {
        const py::tuple t = r;
        out.stern = t[0].cast<double>();
        out.theta_cmd = t[1].cast<double>();
      } else {
        PyErr_SetString(PyExc_TypeError,
                        ("update() must return the stern command (a float), a (stern, theta_cmd) pair or an "
                         "Output, got " +
                         py::str(py::type::of(r).attr("__name__")).cast<std::string>())
                            .c_str());
        throw py::error_already_set();
      }
    } catch (py::error_already_set& e) {
      raised(e, when());
    } catch (const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError, "update() returned something that is not a number");
      py::error_already_set e;
      raised(e, when());
    }
  }
  read_signals(m.t);
  return out;
}

double PyController::get(std::string_view param) const {
  (void)table_.get(param);  // unknown names throw, with the closest known one
  py::gil_scoped_acquire gil;
  return object_.attr(std::string(param).c_str()).cast<double>();
}

void PyController::set(std::string_view param, double value) {
  table_.set(param, value);
  py::gil_scoped_acquire gil;
  object_.attr(std::string(param).c_str()) = value;
}

void PyController::signal_values(std::span<double> out) const {
  if (out.size() != signal_values_now_.size())
    throw std::invalid_argument("PyController::signal_values: wrong span size");
  std::copy(signal_values_now_.begin(), signal_values_now_.end(), out.begin());
}

void bind_controller_types(py::module_& m) {
  py::class_<control::Measurement>(m, "Measurement",
                                   "What a controller is told about the vehicle at a control tick (the true "
                                   "state, or the sensors through the estimator). Valid during the call: "
                                   "the same object is refilled at the next tick (copy() keeps one).")
      .def(py::init<>())
      .def_readonly("t", &control::Measurement::t, "time [s]")
      .def_readonly("x", &control::Measurement::x, "north [m]")
      .def_readonly("y", &control::Measurement::y, "east [m]")
      .def_readonly("z", &control::Measurement::z, "depth [m]")
      .def_readonly("phi", &control::Measurement::phi, "roll [rad]")
      .def_readonly("theta", &control::Measurement::theta, "pitch [rad]")
      .def_readonly("psi", &control::Measurement::psi, "yaw [rad]")
      .def_readonly("u", &control::Measurement::u, "surge velocity [m/s]")
      .def_readonly("v", &control::Measurement::v, "sway velocity [m/s]")
      .def_readonly("w", &control::Measurement::w, "heave velocity [m/s]")
      .def_readonly("p", &control::Measurement::p, "roll rate [rad/s]")
      .def_readonly("q", &control::Measurement::q, "pitch rate [rad/s]")
      .def_readonly("r", &control::Measurement::r, "yaw rate [rad/s]")
      .def_readonly("z_dot", &control::Measurement::z_dot, "depth rate [m/s]")
      .def(
          "copy", [](const control::Measurement& s) { return s; }, "An independent copy.");
  py::class_<control::Reference>(m, "Reference", "What the controller is asked to follow at this tick.")
      .def(py::init<>())
      .def_readonly("z", &control::Reference::z, "depth reference [m]")
      .def_readonly("z_dot", &control::Reference::z_dot, "its rate [m/s]")
      .def_readonly("z_ddot", &control::Reference::z_ddot, "its acceleration [m/s^2]")
      .def_readonly("theta", &control::Reference::theta, "pitch command [rad] (pitch-loop controllers)")
      .def_readonly("u", &control::Reference::u, "surge-speed reference [m/s]")
      .def(
          "copy", [](const control::Reference& s) { return s; }, "An independent copy.");
  py::class_<control::ActuatorFeedback>(m, "ActuatorFeedback",
                                        "What the stern plane did with the previous command.")
      .def(py::init<>())
      .def_readonly("stern_saturated", &control::ActuatorFeedback::stern_saturated,
                    "angle or rate limit active")
      .def_readonly("stern_applied", &control::ActuatorFeedback::stern_applied, "applied angle [rad]")
      .def(
          "copy", [](const control::ActuatorFeedback& s) { return s; }, "An independent copy.");
  py::class_<control::Output>(m, "Output", "A controller's command: the stern plane, and a pitch command.")
      .def(py::init([](double stern, double theta_cmd) {
             return control::Output{stern, theta_cmd};
           }),
           py::arg("stern"), py::arg("theta_cmd") = 0.0)
      .def_readwrite("stern", &control::Output::stern, "stern-plane command [rad]")
      .def_readwrite("theta_cmd", &control::Output::theta_cmd, "pitch command [rad], recorded as pitch_cmd");
}

}  // namespace divesim::python
