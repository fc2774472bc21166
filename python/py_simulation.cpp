#include "py_simulation.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "common/number_format.hpp"
#include "py_controller.hpp"
#include "py_scenario.hpp"
#include "py_telemetry.hpp"
#include "sim/closed_loop_source.hpp"
#include "sim/run_output.hpp"
#include "sim/simulation.hpp"
#include "telemetry/metrics.hpp"

namespace divesim::python {
namespace {

// How often a run started from Python looks for a pending signal (Ctrl-C) [control ticks].
constexpr std::int64_t kSignalCheckTicks = 2000;

struct RunResult {
  TelemetryHandle telemetry;
  std::shared_ptr<const scenario::Scenario> scenario;
  bool completed = false;
  double wall_s = 0;

  std::string metrics_json() const {
    return telemetry::metrics_json(
        telemetry::compute_metrics(*telemetry.data, scenario->actuators.limits.stern.angle_limit));
  }
};

// metrics.json as a dict, with the figures of the tracked step response (depth, else pitch) also at
// the top level, and t90_s for its rise time.
py::dict metrics_dict(const RunResult& r) {
  py::dict d = py::module_::import("json").attr("loads")(r.metrics_json());
  for (const char* loop : {"depth", "pitch"}) {
    if (!d.contains(loop)) continue;
    const py::dict step = d[loop];
    for (const auto& [k, v] : step)
      if (!d.contains(k)) d[k] = v;
    d["t90_s"] = step["rise_time_t90_s"];
    break;
  }
  return d;
}

// A scenario's simulation with its command source, the registered controller or a Python one.
struct Session {
  std::shared_ptr<scenario::Scenario> scenario;  // shared with results; replaced, never changed, on an edit
  std::unique_ptr<sim::Simulation> simulation;
  sim::ClosedLoopSource* closed = nullptr;  // owned by simulation; nullptr when open loop
  double wall_s = 0;
  std::string failure;  // why the run cannot go on (a Python controller raised), or empty

  Session(const ScenarioHandle& handle, const py::object& controller)
      : scenario(std::make_shared<scenario::Scenario>(handle.scenario())) {
    std::unique_ptr<sim::CommandSource> source;
    if (!controller.is_none()) {
      if (!scenario->control)
        throw py::value_error("scenario '" + scenario->name +
                              "' is open loop: a controller needs its [control] section (rate, speed hold) "
                              "and its [reference]");
      auto made = std::make_unique<PyController>(controller);
      const control::ControllerRole role = made->role();
      try {
        source = std::make_unique<sim::ClosedLoopSource>(*scenario, std::move(made), role);
      } catch (const std::invalid_argument& e) {
        throw py::value_error(e.what());
      }
    } else {
      source = sim::make_command_source(*scenario);
    }
    closed = dynamic_cast<sim::ClosedLoopSource*>(source.get());
    // The constructor's reset asks the controller for its first command (t = 0).
    simulation = std::make_unique<sim::Simulation>(*scenario, std::move(source));
  }

  // The run so far; take: the telemetry is moved out (the session ends), else copied.
  RunResult result(bool take = false) {
    RunResult r;
    r.telemetry.data = std::make_shared<const telemetry::Telemetry>(take ? simulation->take_telemetry()
                                                                         : simulation->telemetry());
    r.scenario = scenario;
    r.completed = simulation->status() == sim::RunStatus::Finished;
    r.wall_s = wall_s;
    return r;
  }

  // Runs until max_ticks more control ticks are done (or the end); the GIL released meanwhile.
  // A Python controller's exception stops the run and is raised as divesim.ControllerError with the
  // telemetry so far in its .result.
  sim::RunStatus advance(std::int64_t max_ticks) {
    if (!failure.empty()) throw std::runtime_error("the simulation has stopped: " + failure);
    std::optional<ControllerRaised> raised;
    bool interrupted = false;
    {
      py::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      try {
        for (std::int64_t i = 0; i < max_ticks && simulation->status() == sim::RunStatus::Running; ++i) {
          simulation->advance();
          if ((simulation->control_tick() % kSignalCheckTicks) == 0) {
            py::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() != 0) {
              interrupted = true;
              break;
            }
          }
        }
      } catch (const ControllerRaised& e) {
        raised.emplace(e);
      }
      wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (interrupted) throw py::error_already_set();
    if (raised) fail(*raised);
    return simulation->status();
  }

  [[noreturn]] void fail(const ControllerRaised& e) {
    failure = e.what();
    // The telemetry so far, marked incomplete, as a failed run's is.
    RunResult r = result();
    auto t = std::make_shared<telemetry::Telemetry>(*r.telemetry.data);
    t->complete = false;
    t->stop_reason = failure;
    r.telemetry.data = t;
    r.completed = false;
    raise_controller_error(e, py::cast(r));
  }

  [[noreturn]] static void raise_controller_error(const ControllerRaised& e, const py::object& result) {
    const py::object type = py::module_::import("divesim._controller").attr("ControllerError");
    py::object error = type(e.what());
    error.attr("result") = result;
    PyException_SetCause(error.ptr(), e.error().value().inc_ref().ptr());
    PyErr_SetObject(type.ptr(), error.ptr());
    throw py::error_already_set();
  }
};

std::unique_ptr<Session> open_session(const ScenarioHandle& scenario, const py::object& controller) {
  try {
    return std::make_unique<Session>(scenario, controller);
  } catch (const ControllerRaised& e) {
    Session::raise_controller_error(e, py::none());
  }
}

py::dict sample_dict(const sim::Simulation& s) {
  const telemetry::Sample& c = s.current();
  py::dict d;
  const auto& names = telemetry::telemetry_sample_columns();
  for (const auto& col : names) d[col.name] = c.*col.member;
  if (s.telemetry().propeller)
    for (const auto& col : telemetry::telemetry_sample_propeller_columns()) d[col.name] = c.*col.member;
  for (std::size_t i = 0; i < c.signals.size(); ++i) d[py::str(s.telemetry().signal_names[i])] = c.signals[i];
  return d;
}

const char* status_name(sim::RunStatus s) {
  switch (s) {
    case sim::RunStatus::Running:
      return "running";
    case sim::RunStatus::Finished:
      return "finished";
    case sim::RunStatus::Failed:
      return "failed";
  }
  return "failed";
}

sim::ClosedLoopSource& closed_loop(Session& s) {
  if (!s.closed)
    throw py::value_error("scenario '" + s.scenario->name + "' is open loop: it has no controller");
  return *s.closed;
}

// The GUI's live reference edit: from the next control tick on, the new value (at once, no ramp).
template <typename Point>
void edit_from_now(std::vector<Point>& points, Point point) {
  std::erase_if(points, [&](const Point& p) { return p.t >= point.t; });
  points.push_back(point);
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<RunResult>(m, "RunResult", "What divesim.run gives back.")
      .def_property_readonly(
          "telemetry", [](const RunResult& r) { return r.telemetry; },
          "The samples (divesim.Telemetry: NumPy arrays by column name).")
      .def_property_readonly("metrics", &metrics_dict,
                             "metrics.json as a dict; the tracked step response's figures (depth, else "
                             "pitch) also at the top level, with t90_s its rise time.")
      .def_property_readonly(
          "completed", [](const RunResult& r) { return r.completed; },
          "True when the run reached the scenario's duration.")
      .def_property_readonly(
          "stop_reason", [](const RunResult& r) { return r.telemetry.data->stop_reason; },
          "Why it stopped early ('' when it completed).")
      .def_property_readonly(
          "wall_s", [](const RunResult& r) { return r.wall_s; }, "Wall time of the simulation [s].")
      .def("metrics_json", &RunResult::metrics_json, "The metrics.json text `divesim run` writes.")
      .def(
          "write",
          [](const RunResult& r, const std::filesystem::path& dir) {
            std::filesystem::create_directories(dir);
            sim::write_run_output(dir, *r.scenario, *r.telemetry.data);
          },
          py::arg("dir"),
          "Writes telemetry.csv, scenario.toml and metrics.json into dir, as `divesim run -o dir`.");

  m.def(
      "_run",
      [](const ScenarioHandle& scenario, const py::object& controller) {
        auto session = open_session(scenario, controller);
        session->advance(std::numeric_limits<std::int64_t>::max());
        return session->result(true);
      },
      py::arg("scenario"), py::arg("controller") = py::none());

  py::class_<Session>(m, "_Simulation")
      .def(py::init(&open_session), py::arg("scenario"), py::arg("controller") = py::none())
      .def(
          "step",
          [](Session& s, std::int64_t n) {
            if (n < 0) throw py::value_error("step: n must be >= 0");
            return status_name(s.advance(n));
          },
          py::arg("n") = 1)
      .def("run", [](Session& s) { return status_name(s.advance(std::numeric_limits<std::int64_t>::max())); })
      .def("reset",
           [](Session& s) {
             try {
               s.simulation->reset();
             } catch (const ControllerRaised& e) {
               s.fail(e);
             }
             s.failure.clear();
             s.wall_s = 0;
           })
      .def_property_readonly("time", [](const Session& s) { return s.simulation->time(); })
      .def_property_readonly("control_tick", [](const Session& s) { return s.simulation->control_tick(); })
      .def_property_readonly("control_ticks", [](const Session& s) { return s.simulation->control_ticks(); })
      .def_property_readonly("status", [](const Session& s) { return status_name(s.simulation->status()); })
      .def_property_readonly("stop_reason",
                             [](const Session& s) {
                               return s.failure.empty() ? s.simulation->telemetry().stop_reason : s.failure;
                             })
      .def_property_readonly("state", [](const Session& s) { return sample_dict(*s.simulation); })
      .def("telemetry",
           [](const Session& s) {
             return TelemetryHandle{std::make_shared<const telemetry::Telemetry>(s.simulation->telemetry())};
           })
      .def("result", [](Session& s) { return s.result(); })
      .def(
          "get_parameter",
          [](Session& s, const std::string& name) {
            try {
              return closed_loop(s).controller().get(name);
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("name"))
      .def(
          "set_parameter",
          [](Session& s, const std::string& name, double value) {
            try {
              closed_loop(s).controller().set(name, value);
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("name"), py::arg("value"))
      .def("parameters",
           [](Session& s) {
             std::map<std::string, double> out;
             auto& c = closed_loop(s).controller();
             for (const auto& p : c.parameters()) out[p.name] = c.get(p.name);
             return out;
           })
      .def(
          "set_reference",
          [](Session& s, std::optional<double> depth, std::optional<double> pitch,
             std::optional<double> speed) {
            auto& source = closed_loop(s);
            scenario::ReferenceConfig edited = s.scenario->reference;
            const double t = s.simulation->time();
            if (depth) {
              if (!(*depth >= 0.0 && std::isfinite(*depth)))
                throw py::value_error("reference.depth: expected a depth >= 0 m");
              edit_from_now(edited.depth, scenario::DepthPoint{t, *depth, std::nullopt});
            }
            if (pitch) {
              if (!std::isfinite(*pitch))
                throw py::value_error("reference.pitch: expected a finite pitch [rad]");
              edit_from_now(edited.pitch, scenario::PitchPoint{t, *pitch});
            }
            if (speed) {
              if (!(*speed > 0.0 && std::isfinite(*speed)))
                throw py::value_error("reference.speed: expected a speed > 0 m/s");
              edited.speed = *speed;
            }
            source.set_reference(edited, s.scenario->initial.state);
            auto copy = std::make_shared<scenario::Scenario>(*s.scenario);
            copy->reference = edited;
            s.scenario = copy;
          },
          py::kw_only(), py::arg("depth") = py::none(), py::arg("pitch") = py::none(),
          py::arg("speed") = py::none());
}

}  // namespace divesim::python
