// The compiled part of the Python package divesim (python/divesim/__init__.py is the public face;
// docs/python.md the guide). Everything here calls the engine the CLI uses: no second implementation.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "common/paths.hpp"
#include "control/registry.hpp"
#include "py_controller.hpp"
#include "py_scenario.hpp"
#include "py_simulation.hpp"
#include "py_telemetry.hpp"
#include "sim/linear_analysis.hpp"

namespace divesim::python {
void bind_sweep(py::module_& m);
}

namespace py = pybind11;
using namespace divesim;

namespace {

const char* role_name(control::ControllerRole role) {
  switch (role) {
    case control::ControllerRole::Pitch:
      return "pitch";
    case control::ControllerRole::Depth:
      return "depth";
    case control::ControllerRole::DepthOuter:
      return "depth_outer";
  }
  return "depth";
}

const char* kind_name(control::ParamKind kind) {
  switch (kind) {
    case control::ParamKind::Real:
      return "real";
    case control::ParamKind::Integer:
      return "integer";
    case control::ParamKind::Flag:
      return "flag";
  }
  return "real";
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "DiveSim's engine, compiled (use the package divesim).";
  m.def("_set_data_root", [](const std::filesystem::path& root) { common::set_library_data_root(root); });
  python::bind_controller_types(m);
  python::bind_scenario(m);
  python::bind_telemetry(m);
  python::bind_simulation(m);
  python::bind_sweep(m);
  // divesim.linearize: `divesim linearize`'s analysis, as its linearization.json and its printed report.
  m.def("_linearize", [](const python::ScenarioHandle& h) {
    sim::LinearAnalysis analysis;
    try {
      analysis = sim::analyse_linear(h.scenario());
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    return py::make_tuple(sim::linear_analysis_json(analysis, ""), sim::linear_analysis_text(analysis));
  });
  m.def("_registered_controllers", [] {
    py::list out;
    for (const auto& d : control::registered_controllers())
      out.append(py::make_tuple(d.name, d.summary, role_name(d.role)));
    return out;
  });
  m.def(
      "_controller_declarations",
      [](const std::string& name) {
        control::ControllerPtr c;
        try {
          c = control::create_controller(name);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        py::list params, signals;
        for (const auto& p : c->parameters())
          params.append(
              py::make_tuple(p.name, p.unit, p.description, p.min, p.max, kind_name(p.kind), c->get(p.name)));
        for (const auto& s : c->signals()) signals.append(py::make_tuple(s.name, s.unit, s.description));
        return py::make_tuple(params, signals);
      },
      py::arg("name"));
}
