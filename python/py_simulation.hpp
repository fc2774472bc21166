// divesim.run and divesim.Simulation (docs/python.md): the same sim::Simulation `divesim run` steps,
// with the scenario's registered controller or a Python one (py_controller.hpp) in its place. The GIL
// is released while C++ runs (a Python controller takes it back for its calls only), so Python
// threads run scenarios in parallel.
#pragma once

#include <pybind11/pybind11.h>

namespace divesim::python {

namespace py = pybind11;

void bind_simulation(py::module_& m);

}  // namespace divesim::python
