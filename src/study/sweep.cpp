#include "sepdyn/study/sweep.hpp"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "number_text.hpp"
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/io/run_metrics.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {

SweepMetric parse_sweep_metric(const std::string& field, const std::string& text) {
  const auto colon = text.rfind(':');
  const std::string statistic = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool known = statistic == "min" || statistic == "max" || statistic == "final" ||
                     statistic == "peak" || statistic == "excursion" || statistic == "settle";
  if (colon == std::string::npos || colon == 0 || !known) {
    throw InputError(field + " = " + text +
                     ": expected COLUMN:STATISTIC, the statistic min, max, final, peak, "
                     "excursion or settle");
  }
  return {text.substr(0, colon), statistic};
}

std::size_t sweep_size(const SweepSpec& spec) {
  std::size_t n = 1;
  for (const ParameterAxis& a : spec.grid) n *= static_cast<std::size_t>(a.count);
  return n * (spec.random.empty() ? 1 : spec.samples);
}

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

using detail::number_text;

// the grid's values of run `index` (row-major: the last axis fastest; the samples faster
// still), then the random axes' for its sample
std::vector<double> grid_values(const SweepSpec& spec,
                                std::size_t index,
                                const std::vector<std::vector<std::size_t>>& strata) {
  std::vector<double> values(spec.grid.size() + spec.random.size());
  if (!spec.random.empty()) {
    const std::size_t sample = index % spec.samples;
    index /= spec.samples;
    for (std::size_t r = 0; r < spec.random.size(); ++r) {
      const double u =
          random_unit(r, sample, spec.seed, spec.latin_hypercube ? &strata[r] : nullptr);
      values[spec.grid.size() + r] = random_value(spec.random[r], u);
    }
  }
  for (std::size_t a = spec.grid.size(); a-- > 0;) {
    const auto n = static_cast<std::size_t>(spec.grid[a].count);
    values[a] = spec.grid[a].values()[index % n];
    index /= n;
  }
  return values;
}

std::string variable_name(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return out;
}

// the row's numbers in sweep_keep_variables' order
std::vector<double> keep_values(const SweepSpec& spec, const SweepRow& r) {
  std::vector<double> v = {static_cast<double>(r.run)};
  v.insert(v.end(), r.values.begin(), r.values.end());
  v.push_back(r.status == "completed");
  v.push_back(r.status == "stopped");
  v.push_back(r.status == "failed" || r.status == "invalid");
  v.push_back(!r.first_event.empty());
  for (const double x :
       {r.end_time, r.first_event_time, r.min_normal, r.friction_needed, r.energy_residual})
    v.push_back(x);
  v.insert(v.end(), r.metrics.begin(), r.metrics.end());
  if (r.metrics.size() < spec.metrics.size())
    v.resize(v.size() + spec.metrics.size() - r.metrics.size(), kNone);
  return v;
}

double evaluate_keep_if(const SweepSpec& spec, std::vector<double> values) {
  const std::vector<std::string> names = sweep_keep_variables(spec);
  mu::Parser p;
  for (std::size_t i = 0; i < names.size(); ++i) p.DefineVar(names[i], &values[i]);
  p.SetExpr(spec.keep_if);
  return p.Eval();
}

void collect_seed_paths(const nlohmann::json& j,
                        const std::string& path,
                        std::vector<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      const std::string child = path.empty() ? key : path + "." + key;
      if (key == "seed" && value.is_number()) {
        out.push_back(child);
      } else {
        collect_seed_paths(value, child, out);
      }
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      collect_seed_paths(j[i], path + "[" + std::to_string(i) + "]", out);
  }
}

// a figure of a column, as summary.json has it where it has it (the settle times, the excursions,
// the final values, the peak drive loads)
double metric_value(const SweepMetric& metric, const Trajectory& tr, double period) {
  const std::vector<double> x = tr.series(metric.column);
  const std::string& stat = metric.statistic;
  if (stat == "settle") return settle_time(tr.series("time"), x, period);
  if (stat == "excursion") return largest_excursion(x);
  if (stat == "peak") return peak_value(x);
  if (stat == "final") return x.back();
  double v = x.front();
  for (const double e : x) v = stat == "min" ? std::min(v, e) : std::max(v, e);
  return v;
}

// the columns a row reads: the contacts' loading, the energy balance, the metrics
std::vector<std::string> row_columns(const SweepSpec& spec, const System& system) {
  std::vector<std::string> columns = {"time"};
  for (const Contact& c : system.contacts()) {
    for (const char* part : {".shear", ".normal", ".mode"}) columns.push_back(c.spec.name + part);
  }
  if (system.account_offset() >= 0) columns.emplace_back("energy_residual");
  for (const SweepMetric& m : spec.metrics) columns.push_back(m.column);
  return columns;
}

// What a worker thread keeps from one run to the next (SweepRunner): the system of its last
// run, the overrides that built it but for the `initial` section's, and a Simulator on it.
struct SweepWorker {
  std::vector<std::string> built_by;
  std::shared_ptr<const System> system;
  std::unique_ptr<Simulator> simulator;  // on *system
  std::size_t systems_built = 0;
};

// the overrides that reach the system: all but the start's (`initial`)
std::vector<std::string> system_overrides(const std::vector<std::string>& sets) {
  std::vector<std::string> out;
  for (const std::string& set : sets) {
    const std::string path = set.substr(0, set.find('='));
    const bool start =
        path.rfind("initial", 0) == 0 && (path.size() == 7 || path[7] == '.' || path[7] == '[');
    if (!start) out.push_back(set);
  }
  return out;
}

// the run's scenario, on the worker's kept system when only the start differs from the run
// that built it; the worker keeps a system it builds
ScenarioFile worker_scenario(SweepWorker& worker,
                             const ParsedScenario& parsed,
                             const std::vector<std::string>& sets) {
  std::vector<std::string> built_by = system_overrides(sets);
  if (worker.system && built_by == worker.built_by) return parsed.build(sets, worker.system);
  ScenarioFile file = parsed.build(sets);
  worker.simulator.reset();  // before the system it runs on
  worker.system = file.scenario.system;
  worker.built_by = std::move(built_by);
  worker.simulator = std::make_unique<Simulator>(*worker.system);
  ++worker.systems_built;
  return file;
}

SweepRow sweep_run(const SweepSpec& spec,
                   SweepWorker& worker,
                   const ParsedScenario* parsed,
                   std::size_t index,
                   const std::vector<std::vector<std::size_t>>& strata,
                   const std::vector<std::string>& seed_paths) {
  SweepRow row;
  row.run = index;
  row.values = grid_values(spec, index, strata);
  std::vector<std::string> sets = spec.sets;
  for (std::size_t a = 0; a < row.values.size(); ++a) {
    const std::string& path =
        a < spec.grid.size() ? spec.grid[a].path : spec.random[a - spec.grid.size()].path;
    sets.push_back(path + "=" + number_text(row.values[a]));
    if (a) row.set += ' ';
    row.set.append("--set ").append(sets.back());
  }
  for (std::size_t k = 0; k < seed_paths.size(); ++k) {
    sets.push_back(seed_paths[k] + "=" + std::to_string(run_seed(spec.seed, index, k)));
    row.set.append(" --set ").append(sets.back());
  }
  row.first_event_time = row.min_normal = row.friction_needed = row.energy_residual = kNone;
  row.metrics.assign(spec.metrics.size(), kNone);
  try {
    // the text read and parsed once a sweep (SweepRunner); a file that cannot be read
    // says so in every row
    ScenarioFile file =
        parsed ? worker_scenario(worker, *parsed, sets) : load_scenario(spec.file, sets);
    file.scenario.simulation.interrupt = spec.interrupt;
    const auto simulate_run = [&](const Scenario& scenario) {
      if (parsed) return worker.simulator->run(scenario.initial_state(), scenario.simulation);
      return run(scenario);
    };
    // a run whose time series is not kept computes only the columns its row reads; one kept by
    // --keep-if is run again whole (the same run: the same numbers)
    const bool keeps_first = index < spec.keep_first && !spec.keep_folder.empty();
    if (!keeps_first) file.scenario.simulation.columns = row_columns(spec, *file.scenario.system);
    SimulationResult r = simulate_run(file.scenario);
    row.wall_time = r.wall_time;
    row.status = r.completed ? (r.stopped_by.empty() ? "completed" : "stopped") : "failed";
    if (r.interrupted) row.status = "interrupted";
    row.message = r.completed ? r.stopped_by : r.error;
    const Trajectory& tr = r.trajectory;
    if (tr.num_rows() > 0) row.end_time = tr.at(tr.num_rows() - 1, 0);
    if (!r.events.empty()) {
      row.first_event_time = r.events.front().time;
      row.first_event = r.events.front().contact + " " + to_string(r.events.front().kind);
    }
    // the row's figures straight from the trajectory: the whole summary only for a kept run.
    // The least normal force is the supports' (the contacts on the base), when there are any: a
    // joint's stop or a hand's grip that never closes would hold it at 0 in every run
    const auto& contacts = file.scenario.system->contacts();
    const bool on_base = std::any_of(contacts.begin(), contacts.end(),
                                     [](const Contact& c) { return c.surface == 0; });
    for (const Contact& c : contacts) {
      if (tr.num_rows() == 0) break;
      const ContactLoading loading = contact_loading(tr, c.spec.name);
      if (std::isfinite(loading.min_normal) && (!on_base || c.surface == 0))
        row.min_normal = std::isnan(row.min_normal) ? loading.min_normal
                                                    : std::min(row.min_normal, loading.min_normal);
      if (loading.stuck)
        row.friction_needed = std::isnan(row.friction_needed)
                                  ? loading.friction_needed
                                  : std::max(row.friction_needed, loading.friction_needed);
    }
    if (file.scenario.system->account_offset() >= 0 && tr.num_rows() > 0)
      row.energy_residual = largest_energy_residual(tr);
    for (std::size_t m = 0; m < spec.metrics.size() && tr.num_rows() > 0; ++m)
      row.metrics[m] = metric_value(spec.metrics[m], tr, file.disturbance_period);
    // its time series kept, when asked for
    const bool keep =
        index < spec.keep_first ||
        (!spec.keep_if.empty() && evaluate_keep_if(spec, keep_values(spec, row)) != 0.0);
    if (keep && !spec.keep_folder.empty() && !file.scenario.simulation.columns.empty()) {
      file.scenario.simulation.columns.clear();
      r = simulate_run(file.scenario);
    }
    if (keep && !spec.keep_folder.empty()) {
      const std::filesystem::path dir =
          std::filesystem::path(spec.keep_folder) / ("run-" + std::to_string(index));
      std::filesystem::create_directories(dir);
      write_csv(tr, (dir / "timeseries.csv").string());
      nlohmann::json kept = make_summary(file, r);
      kept["sweep_run"] = {{"run", index}, {"set", row.set}};
      write_summary(kept, (dir / "summary.json").string());
    }
  } catch (const InputError& e) {
    row.status = "invalid";
    row.message = e.what();
  }
  return row;
}

}  // namespace

namespace {

// the scenario as the sweep's own --set builds it, before any axis; none when it does not load
// (every run then reports the scenario's error itself)
std::optional<ScenarioFile> sweep_scenario(const SweepSpec& spec) {
  try {
    return spec.file.empty() ? parse_scenario(spec.text, "<string>", spec.sets)
                             : load_scenario(spec.file, spec.sets);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::vector<SweepMetric> standard_metrics(const Model& model) {
  std::vector<SweepMetric> out;
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    const Coordinate& c = model.coordinates()[static_cast<std::size_t>(k)];
    if (!c.is_angle) continue;
    for (const char* stat : {"settle", "excursion", "final"}) out.push_back({c.name, stat});
  }
  for (const BaseCoordinate& b : model.base_coordinates())
    out.push_back({drive_column_prefix(model, b) + ".drive", "peak"});
  return out;
}

}  // namespace

void add_standard_metrics(SweepSpec& spec, const std::string& field) {
  const std::optional<ScenarioFile> file = sweep_scenario(spec);
  if (!file) return;
  spec.seed_fields.emplace();
  collect_seed_paths(file->resolved, "", *spec.seed_fields);
  const Trajectory columns = make_trajectory(*file->scenario.system);
  const std::vector<std::string>& names = columns.names();
  for (const SweepMetric& m : spec.metrics) {
    if (std::find(names.begin(), names.end(), m.column) != names.end()) continue;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(field + " = " + m.name() + ": '" + m.column +
                     "' is no column of the runs' time series (expected one of: " + list + ")");
  }
  std::vector<SweepMetric> all = standard_metrics(file->scenario.system->model());
  const auto listed = [&](const SweepMetric& m) {
    return std::any_of(all.begin(), all.end(),
                       [&](const SweepMetric& a) { return a.name() == m.name(); });
  };
  for (const SweepMetric& m : spec.metrics)
    if (!listed(m)) all.push_back(m);
  spec.metrics = std::move(all);
}

std::vector<std::string> sweep_seed_paths(const SweepSpec& spec) {
  if (spec.fixed_seeds) return {};
  std::vector<std::string> found;
  if (spec.seed_fields) {
    found = *spec.seed_fields;
  } else if (const std::optional<ScenarioFile> file = sweep_scenario(spec)) {
    collect_seed_paths(file->resolved, "", found);
  }
  const auto fixed = [&](const std::string& path) {
    for (const auto& a : spec.grid)
      if (a.path == path) return true;
    for (const auto& a : spec.random)
      if (a.path == path) return true;
    for (const std::string& set : spec.sets)
      if (set.rfind(path + "=", 0) == 0) return true;
    return false;
  };
  std::vector<std::string> out;
  for (const std::string& path : found)
    if (!fixed(path)) out.push_back(path);
  return out;
}

namespace {

// the spec with its file's text (none when it cannot be read: each run's row then says so)
SweepSpec with_file_text(SweepSpec spec) {
  if (!spec.file.empty()) {
    if (std::ifstream in(spec.file); in) {
      std::stringstream text;
      text << in.rdbuf();
      spec.text = text.str();
    }
  }
  return spec;
}

std::vector<std::vector<std::size_t>> latin_hypercube_strata(const SweepSpec& spec) {
  std::vector<std::vector<std::size_t>> strata;
  if (spec.latin_hypercube) {
    for (std::size_t r = 0; r < spec.random.size(); ++r)
      strata.push_back(latin_strata(r, spec.samples, spec.seed));
  }
  return strata;
}

}  // namespace

// the file read once, not once a run
struct SweepRunner::Shared {
  explicit Shared(const SweepSpec& given)
      : spec(with_file_text(given)),
        seed_paths(sweep_seed_paths(spec)),
        strata(latin_hypercube_strata(spec)),
        readable(spec.file.empty() || !spec.text.empty()),
        parsed(spec.text, spec.file.empty() ? "<string>" : spec.file) {}
  SweepSpec spec;
  std::vector<std::string> seed_paths;
  std::vector<std::vector<std::size_t>> strata;
  bool readable = false;
  // the text parsed once; every worker reads the one document (immutable) for each of its runs
  const ParsedScenario parsed;
  oneapi::tbb::enumerable_thread_specific<SweepWorker> workers;
};

SweepRunner::SweepRunner(const SweepSpec& spec) : shared_(std::make_unique<Shared>(spec)) {}

SweepRunner::~SweepRunner() = default;

std::vector<SweepRow> SweepRunner::run(const std::vector<std::size_t>& todo,
                                       const std::function<void(const SweepRow&)>& finished_one) {
  Shared& sh = *shared_;
  const SweepSpec& spec = sh.spec;
  std::vector<SweepRow> rows(todo.size());
  std::vector<char> finished(todo.size(), 0);
  const int threads = spec.threads > 0 ? spec.threads : oneapi::tbb::info::default_concurrency();
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    // one run per task: runs differ in length, so the pool balances them as they finish
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<std::size_t>(0, todo.size(), 1),
        [&](const oneapi::tbb::blocked_range<std::size_t>& range) {
          for (std::size_t k = range.begin(); k != range.end(); ++k) {
            if (spec.interrupt && spec.interrupt->load()) return;
            rows[k] = sweep_run(spec, sh.workers.local(), sh.readable ? &sh.parsed : nullptr,
                                todo[k], sh.strata, sh.seed_paths);
            if (rows[k].status == "interrupted") return;
            finished[k] = 1;
            if (finished_one) finished_one(rows[k]);
          }
        },
        oneapi::tbb::simple_partitioner());
  });
  std::vector<SweepRow> out;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (finished[k]) out.push_back(std::move(rows[k]));
  return out;
}

std::size_t SweepRunner::systems_built() const {
  std::size_t n = 0;
  for (const SweepWorker& w : shared_->workers) n += w.systems_built;
  return n;
}

std::vector<std::string> sweep_keep_variables(const SweepSpec& spec) {
  std::vector<std::string> names = {"run"};
  for (const ParameterAxis& a : spec.grid) names.push_back(variable_name(a.path));
  for (const RandomAxis& a : spec.random) names.push_back(variable_name(a.path));
  for (const char* n :
       {"completed", "stopped", "failed", "event", "end_time_s", "first_event_time_s",
        "min_normal_N", "friction_needed", "energy_residual_J"})
    names.emplace_back(n);
  for (const SweepMetric& m : spec.metrics) names.push_back(variable_name(m.name()));
  return names;
}

void check_sweep(const SweepSpec& spec) {
  check_input(!spec.grid.empty() || !spec.random.empty(), "--grid", "none",
              "give at least one PATH=FROM:TO:COUNT (or a --random axis)");
  check_input(spec.samples >= 1, "--samples", spec.samples, "must be at least 1");
  // a field swept twice, or swept and set, would be reported with values its runs did not use:
  // the last of them is the one each run takes
  std::vector<std::pair<std::string, const char*>> axes;  // path, how it is swept
  for (const ParameterAxis& a : spec.grid) axes.emplace_back(a.path, "--grid");
  for (const RandomAxis& a : spec.random) axes.emplace_back(a.path, "--random");
  for (std::size_t j = 0; j < axes.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      check_input(axes[i].first != axes[j].first, axes[j].second, axes[j].first,
                  "is already an axis of the sweep (" + std::string(axes[i].second) +
                      "); give each field one axis");
    }
  }
  for (const std::string& set : spec.sets) {
    const std::string path = set.substr(0, set.find('='));
    for (const auto& [axis, kind] : axes) {
      check_input(path != axis, "--set", set,
                  axis + " is an axis of the sweep (" + kind +
                      "), which sets it in every run; leave out the --set");
    }
  }
  if (spec.keep_if.empty()) return;
  try {
    SweepRow probe;
    probe.values.assign(spec.grid.size() + spec.random.size(), 0.0);
    probe.metrics.assign(spec.metrics.size(), 0.0);
    evaluate_keep_if(spec, keep_values(spec, probe));
  } catch (const mu::Parser::exception_type& e) {
    std::string names;
    for (const std::string& n : sweep_keep_variables(spec))
      names += (names.empty() ? "" : ", ") + n;
    throw InputError("--keep-if = '" + spec.keep_if + "': " + e.GetMsg() +
                     " (expected an expression over " + names + ")");
  }
}

void check_not_all_invalid(const std::vector<SweepRow>& rows, std::size_t expected) {
  // a grid path or a metric column that does not exist makes every run invalid: that is the
  // sweep's input error, not a table of failures
  const bool all_invalid = std::all_of(rows.begin(), rows.end(),
                                       [](const SweepRow& r) { return r.status == "invalid"; });
  if (!rows.empty() && all_invalid && rows.size() == expected)
    throw InputError("every run of the sweep is invalid; the first: " + rows.front().message);
}

std::vector<SweepRow> run_sweep(const SweepSpec& spec,
                                const std::set<std::size_t>& done,
                                const std::function<void(std::size_t, std::size_t)>& progress,
                                const std::function<void(const SweepRow&)>& finished) {
  check_sweep(spec);
  const std::size_t total = sweep_size(spec);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < total; ++i)
    if (!done.count(i)) todo.push_back(i);
  std::atomic<std::size_t> count{0};
  std::vector<SweepRow> out = SweepRunner(spec).run(todo, [&](const SweepRow& row) {
    if (finished) finished(row);
    const std::size_t n = ++count;
    if (progress) progress(n + done.size(), total);
  });
  check_not_all_invalid(out, todo.size());
  return out;
}

}  // namespace sepdyn
