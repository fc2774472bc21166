// divesim.sweep: the runs of a sweep file (engine/sweep, as `divesim sweep`), on C++ threads with the
// GIL released, reduced to the run table and the per-case envelopes as NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <numeric>
#include <thread>

#include "common/input_error.hpp"
#include "sweep/definition.hpp"
#include "sweep/plan.hpp"
#include "sweep/run.hpp"
#include "sweep/summary.hpp"

namespace divesim::python {

namespace py = pybind11;

namespace {

py::array_t<double> array_of(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict run_table(const sweep::SweepDefinition& def, const std::vector<sweep::RunRecord>& records) {
  const auto n = static_cast<py::ssize_t>(records.size());
  py::array_t<std::int64_t> index(n), case_index(n), sample(n);
  py::array_t<std::uint64_t> seed(n);
  py::array_t<bool> complete(n);
  const auto& metric_names = sweep::run_metric_names();
  const auto& failure_names = sweep::failure_kind_names();
  std::vector<std::vector<double>> metrics(metric_names.size(), std::vector<double>(records.size()));
  std::vector<std::vector<double>> plant(def.perturbed.size(), std::vector<double>(records.size()));
  std::vector<py::array_t<bool>> failures;
  for (std::size_t k = 0; k < failure_names.size(); ++k) failures.emplace_back(n);
  std::vector<std::string> case_id(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    const auto at = static_cast<py::ssize_t>(i);
    index.mutable_at(at) = r.index;
    case_index.mutable_at(at) = static_cast<std::int64_t>(r.case_index);
    sample.mutable_at(at) = r.sample;
    seed.mutable_at(at) = r.seed;
    complete.mutable_at(at) = r.complete;
    case_id[i] = def.cases[r.case_index].id;
    for (std::size_t m = 0; m < metric_names.size(); ++m) metrics[m][i] = r.metrics[m];
    for (std::size_t p = 0; p < plant.size(); ++p) plant[p][i] = r.plant[p];
    for (std::size_t k = 0; k < failure_names.size(); ++k)
      failures[k].mutable_at(at) =
          std::find(r.failures.begin(), r.failures.end(), failure_names[k]) != r.failures.end();
  }
  py::dict table;
  table["index"] = index;
  table["case_index"] = case_index;
  table["case"] = py::array(py::cast(case_id));
  table["sample"] = sample;
  table["seed"] = seed;
  table["complete"] = complete;
  for (std::size_t m = 0; m < metric_names.size(); ++m)
    table[py::str(std::string(metric_names[m]))] = array_of(metrics[m]);
  for (std::size_t p = 0; p < plant.size(); ++p)
    table[py::str("plant." + def.perturbed[p])] = array_of(plant[p]);
  for (std::size_t k = 0; k < failure_names.size(); ++k)
    table[py::str("failed." + std::string(failure_names[k]))] = failures[k];
  return table;
}

py::dict band(const sweep::Band& b, const std::string& prefix, py::dict d) {
  d[py::str(prefix + "_min")] = array_of(b.min);
  d[py::str(prefix + "_p05")] = array_of(b.p05);
  d[py::str(prefix + "_p50")] = array_of(b.p50);
  d[py::str(prefix + "_p95")] = array_of(b.p95);
  d[py::str(prefix + "_max")] = array_of(b.max);
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def(
      "_sweep",
      [](const std::filesystem::path& path, unsigned threads, std::optional<std::int64_t> runs) {
        sweep::SweepDefinition def;
        try {
          def = sweep::load_sweep(path);
        } catch (const common::InputError& e) {
          throw py::value_error(e.what());
        }
        const std::int64_t count = runs ? std::min(*runs, def.run_count()) : def.run_count();
        if (count < 0) throw py::value_error("sweep: runs must be >= 0");
        std::vector<std::int64_t> indices(static_cast<std::size_t>(count));
        std::iota(indices.begin(), indices.end(), 0);
        if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
        std::vector<sweep::RunRecord> records;
        {
          py::gil_scoped_release release;
          records = sweep::run_sweep(def, indices, threads);
        }
        const sweep::SweepPlan plan = sweep::plan_of(def);
        py::dict envelopes;
        // Runs are numbered case by case, so a partial sweep (runs < all) has the envelopes of the
        // cases whose runs are all done.
        for (std::size_t c = 0; c < def.cases.size(); ++c) {
          const bool whole =
              static_cast<std::int64_t>((c + 1) * static_cast<std::size_t>(def.samples)) <= count;
          if (!whole) continue;
          const sweep::Envelope e = sweep::case_envelope(plan, records, c);
          py::dict d;
          d["t_s"] = array_of(e.t);
          d["depth_ref_m"] = array_of(e.reference);
          d = band(e.depth, "depth_m", d);
          d = band(e.pitch, "pitch_rad", d);
          d["runs"] = e.runs;
          envelopes[py::str(def.cases[c].id)] = d;
        }
        py::object summary = py::none();  // summary.json, for a whole sweep
        if (count == def.run_count())
          summary = py::module_::import("json").attr("loads")(
              sweep::summary_json(plan, sweep::summarize_sweep(plan, records)));
        return py::make_tuple(run_table(def, records), envelopes, summary, def.run_count());
      },
      py::arg("path"), py::arg("threads") = 0, py::arg("runs") = py::none());
}

}  // namespace divesim::python
