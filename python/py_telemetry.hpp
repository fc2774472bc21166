// A run's telemetry as NumPy arrays by column name (the names of telemetry.csv's header). The fixed
// columns are strided views into the samples themselves (no copy: each array's base keeps the
// telemetry alive, and the arrays are read-only); a signal column is gathered once into its own array,
// since a sample keeps its signals in a vector of its own.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "telemetry/telemetry.hpp"

namespace divesim::python {

namespace py = pybind11;

struct TelemetryHandle {
  std::shared_ptr<const telemetry::Telemetry> data;
};

void bind_telemetry(py::module_& m);

}  // namespace divesim::python
