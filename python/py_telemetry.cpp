#include "py_telemetry.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>

#include "common/input_error.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace divesim::python {
namespace {

using telemetry::Sample;

std::vector<std::string> columns(const telemetry::Telemetry& t) {
  std::vector<std::string> names = telemetry::telemetry_fixed_columns();
  if (t.propeller)
    for (const auto& n : telemetry::telemetry_propeller_columns()) names.push_back(n);
  for (const auto& n : t.signal_names) names.push_back(n);
  return names;
}

py::array view(const TelemetryHandle& h, double Sample::*member) {
  const auto& samples = h.data->samples;
  // The base owns a reference to the telemetry, so the view outlives the handle safely.
  auto* keep = new std::shared_ptr<const telemetry::Telemetry>(h.data);
  py::capsule base(keep,
                   [](void* p) { delete static_cast<std::shared_ptr<const telemetry::Telemetry>*>(p); });
  static const double empty = 0.0;
  const double* first = samples.empty() ? &empty : &(samples.front().*member);
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(samples.size())},
              {static_cast<py::ssize_t>(sizeof(Sample))}, first, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array column(const TelemetryHandle& h, const std::string& name) {
  for (const auto& c : telemetry::telemetry_sample_columns())
    if (name == c.name) return view(h, c.member);
  if (h.data->propeller)
    for (const auto& c : telemetry::telemetry_sample_propeller_columns())
      if (name == c.name) return view(h, c.member);
  const auto& names = h.data->signal_names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] != name) continue;
    const auto& samples = h.data->samples;
    py::array_t<double> a(static_cast<py::ssize_t>(samples.size()));
    auto out = a.mutable_unchecked<1>();
    for (std::size_t k = 0; k < samples.size(); ++k) out(static_cast<py::ssize_t>(k)) = samples[k].signals[i];
    return a;
  }
  throw py::key_error("no telemetry column '" + name + "'");
}

}  // namespace

void bind_telemetry(py::module_& m) {
  py::class_<TelemetryHandle>(m, "Telemetry",
                              "A run's telemetry: NumPy arrays by column name (the header of telemetry.csv, "
                              "e.g. 't_s', 'z_m', 'stern_rad', and the controller's signals such as "
                              "'theta_m[rad]'). The fixed columns are read-only views of the samples, not "
                              "copies.")
      .def("__getitem__", &column, py::arg("column"), "The column as a 1-D float64 array.")
      .def(
          "__len__", [](const TelemetryHandle& h) { return h.data->samples.size(); }, "Number of samples.")
      .def("__contains__",
           [](const TelemetryHandle& h, const std::string& name) {
             const auto names = columns(*h.data);
             return std::find(names.begin(), names.end(), name) != names.end();
           })
      .def("__iter__", [](const TelemetryHandle& h) { return py::iter(py::cast(columns(*h.data))); })
      .def(
          "keys", [](const TelemetryHandle& h) { return columns(*h.data); },
          "The column names, in file order.")
      .def(
          "as_dict",
          [](const TelemetryHandle& h) {
            py::dict d;
            for (const auto& n : columns(*h.data)) d[py::str(n)] = column(h, n);
            return d;
          },
          "Every column, as a dict of arrays.")
      .def_property_readonly("scenario", [](const TelemetryHandle& h) { return h.data->scenario; })
      .def_property_readonly("controller", [](const TelemetryHandle& h) { return h.data->controller; })
      .def_property_readonly(
          "gains", [](const TelemetryHandle& h) { return h.data->gains; },
          "The controller's parameters as run.")
      .def_property_readonly("signal_names", [](const TelemetryHandle& h) { return h.data->signal_names; })
      .def_property_readonly(
          "complete", [](const TelemetryHandle& h) { return h.data->complete; },
          "False when the run stopped early.")
      .def_property_readonly("stop_reason", [](const TelemetryHandle& h) { return h.data->stop_reason; })
      .def(
          "to_csv",
          [](const TelemetryHandle& h) {
            std::ostringstream out;
            telemetry::write_telemetry_csv(*h.data, out);
            return out.str();
          },
          "The telemetry.csv text, byte for byte what `divesim run` writes.")
      .def(
          "write_csv",
          [](const TelemetryHandle& h, const std::filesystem::path& path) {
            telemetry::write_telemetry_csv(*h.data, path);
          },
          py::arg("path"), "Writes telemetry.csv to path, atomically.");
  m.def(
      "read_telemetry",
      [](const std::filesystem::path& path) {
        try {
          return TelemetryHandle{
              std::make_shared<const telemetry::Telemetry>(telemetry::read_telemetry_csv(path))};
        } catch (const common::InputError& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("path"), "Reads a telemetry.csv file; ValueError with file:line:column when malformed.");
}

}  // namespace divesim::python
