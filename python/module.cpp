// The compiled half of the Python package `sepdyn` (python/sepdyn/__init__.py is the other):
// scenarios in, NumPy arrays and JSON text out. Every call that simulates releases the GIL, so
// Python threads (and Dask workers) run in parallel. An InputError is raised in Python as
// sepdyn.InputError, with the CLI's message.

#include <cstring>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "interruptible.hpp"
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_analysis.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/sim/simulate.hpp"
#include "sepdyn/study/sweep.hpp"

namespace py = pybind11;

namespace {

// a scenario as Python holds it: a file (path) or YAML text, and its --set overrides
sepdyn::ScenarioFile load(const std::string& path,
                          const std::string& text,
                          const std::vector<std::string>& sets) {
  return path.empty() ? sepdyn::parse_scenario(text, "<string>", sets)
                      : sepdyn::load_scenario(path, sets);
}

// the parsed scenario's warnings and its resolved fields (JSON text)
py::tuple check(const std::string& path,
                const std::string& text,
                const std::vector<std::string>& sets) {
  const sepdyn::ScenarioFile file = load(path, text, sets);
  return py::make_tuple(file.resolved.dump(), file.warnings, file.scenario.name);
}

py::dict columns_of(const sepdyn::Trajectory& tr) {
  py::dict out;
  const std::size_t rows = tr.num_rows();
  for (std::size_t c = 0; c < tr.num_columns(); ++c) {
    py::array_t<double> column(static_cast<py::ssize_t>(rows));
    double* data = column.mutable_data();
    for (std::size_t r = 0; r < rows; ++r) data[r] = tr.at(r, c);
    out[py::str(tr.names()[c])] = column;
  }
  return out;
}

// (timeseries, units, summary JSON, completed, error); the events are the summary's
py::tuple run(const std::string& path,
              const std::string& text,
              const std::vector<std::string>& sets) {
  auto [result, summary] = sepdyn_python::interruptible([&](const std::atomic<bool>* interrupt) {
    sepdyn::ScenarioFile file = load(path, text, sets);
    file.scenario.simulation.interrupt = interrupt;
    sepdyn::SimulationResult r = sepdyn::run(file.scenario);
    return std::make_pair(std::move(r), sepdyn::make_summary(file, r).dump());
  });
  py::dict units;
  for (std::size_t c = 0; c < result.trajectory.num_columns(); ++c)
    units[py::str(result.trajectory.names()[c])] = result.trajectory.units()[c];
  return py::make_tuple(columns_of(result.trajectory), units, summary, result.completed,
                        result.error);
}

// analysis.json's text: `sepdyn analyze`'s analysis without its options (the same function)
std::string analyze(const std::string& path,
                    const std::string& text,
                    const std::vector<std::string>& sets) {
  const py::gil_scoped_release release;
  sepdyn::ScenarioAnalysisOptions options;
  options.with_sets = [&](const std::vector<std::string>& more) {
    std::vector<std::string> with = sets;
    with.insert(with.end(), more.begin(), more.end());
    return load(path, text, with).scenario;
  };
  return sepdyn::analyze_scenario(load(path, text, sets), options).json.dump();
}

// the sweep's table as columns named as sweep.csv names them: run, the axes' values, status,
// the metrics, message, set
py::dict sweep(const std::string& path,
               const std::string& text,
               const std::vector<std::string>& sets,
               const std::vector<std::string>& grid,
               const std::vector<std::string>& random,
               std::size_t samples,
               std::uint64_t seed,
               bool lhs,
               bool fixed_seeds,
               const std::vector<std::string>& metrics,
               int threads,
               const std::optional<std::vector<std::size_t>>& runs,
               std::size_t keep,
               const std::string& keep_if,
               const std::string& keep_folder) {
  sepdyn::SweepSpec spec;
  spec.file = path;
  spec.text = text;
  spec.sets = sets;
  for (const std::string& g : grid) spec.grid.push_back(sepdyn::parse_parameter_axis("grid", g));
  for (const std::string& r : random) spec.random.push_back(sepdyn::parse_random_axis("random", r));
  spec.samples = samples;
  spec.seed = seed;
  spec.latin_hypercube = lhs;
  spec.fixed_seeds = fixed_seeds;
  for (const std::string& m : metrics)
    spec.metrics.push_back(sepdyn::parse_sweep_metric("metrics", m));
  sepdyn::add_standard_metrics(spec, "metrics");
  spec.threads = threads;
  spec.keep_first = keep;
  spec.keep_if = keep_if;
  spec.keep_folder = keep_folder;
  sepdyn::check_input((keep == 0 && keep_if.empty()) || !keep_folder.empty(), "keep_folder", "''",
                      "is needed to keep time series (keep or keep_if)");
  // a subset of the runs (for a caller that distributes them, e.g. over Dask workers): the
  // others count as done
  std::set<std::size_t> done;
  if (runs) {
    const std::size_t total = sepdyn::sweep_size(spec);
    std::set<std::size_t> wanted;
    for (const std::size_t r : *runs) {
      sepdyn::check_input(r < total, "runs", r,
                          "must be a run index below the sweep's " + std::to_string(total));
      wanted.insert(r);
    }
    for (std::size_t i = 0; i < total; ++i)
      if (!wanted.count(i)) done.insert(i);
  }
  const std::vector<sepdyn::SweepRow> rows =
      sepdyn_python::interruptible([&](const std::atomic<bool>* interrupt) {
        spec.interrupt = interrupt;
        return sepdyn::run_sweep(spec, done);
      });
  const auto n = static_cast<py::ssize_t>(rows.size());
  const auto numbers = [&](auto value) {
    py::array_t<double> a(n);
    for (py::ssize_t i = 0; i < n; ++i)
      a.mutable_data()[i] = value(rows[static_cast<std::size_t>(i)]);
    return a;
  };
  const auto texts = [&](auto value) {
    py::list l;
    for (const sepdyn::SweepRow& r : rows) l.append(value(r));
    return l;
  };
  py::dict out;
  py::array_t<long long> run(n);
  for (py::ssize_t i = 0; i < n; ++i)
    run.mutable_data()[i] = static_cast<long long>(rows[static_cast<std::size_t>(i)].run);
  out["run"] = run;
  std::vector<std::string> axes;
  for (const auto& a : spec.grid) axes.push_back(a.path);
  for (const auto& a : spec.random) axes.push_back(a.path);
  for (std::size_t a = 0; a < axes.size(); ++a)
    out[py::str(axes[a])] = numbers([a](const sepdyn::SweepRow& r) { return r.values[a]; });
  out["status"] = texts([](const sepdyn::SweepRow& r) { return r.status; });
  out["end_time_s"] = numbers([](const sepdyn::SweepRow& r) { return r.end_time; });
  out["first_event_time_s"] = numbers([](const sepdyn::SweepRow& r) { return r.first_event_time; });
  out["first_event"] = texts([](const sepdyn::SweepRow& r) { return r.first_event; });
  out["min_normal_N"] = numbers([](const sepdyn::SweepRow& r) { return r.min_normal; });
  out["friction_needed"] = numbers([](const sepdyn::SweepRow& r) { return r.friction_needed; });
  out["energy_residual_J"] = numbers([](const sepdyn::SweepRow& r) { return r.energy_residual; });
  out["wall_time_s"] = numbers([](const sepdyn::SweepRow& r) { return r.wall_time; });
  for (std::size_t m = 0; m < spec.metrics.size(); ++m)
    out[py::str(spec.metrics[m].name())] =
        numbers([m](const sepdyn::SweepRow& r) { return r.metrics[m]; });
  out["message"] = texts([](const sepdyn::SweepRow& r) { return r.message; });
  out["set"] = texts([](const sepdyn::SweepRow& r) { return r.set; });
  return out;
}

}  // namespace

PYBIND11_MODULE(_sepdyn, m) {
  m.doc() = "sepdyn's compiled core; use the package `sepdyn`";
  py::register_exception<sepdyn::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<sepdyn::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  m.def("check", &check);
  m.def("run", &run);
  m.def("analyze", &analyze);
  m.def("sweep", &sweep);
}
