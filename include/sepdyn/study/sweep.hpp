#pragma once
/// \file
/// Many runs of one scenario over a grid of field values (`sepdyn sweep`): each run's status and
/// metrics as one row of sweep.csv, the runs spread over a oneTBB worker pool. A failing run is
/// a row, not the end of the sweep.

#include <atomic>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sepdyn/analysis/parameter_axis.hpp"
#include "sepdyn/analysis/random_axis.hpp"

namespace sepdyn {

/// A figure of one column of a run's time series (`--metrics th1:max,foot2.normal:min`):
/// - `min`, `max`, `final`: its least, greatest and last value;
/// - `peak`: its value of largest magnitude, with its sign (summary.json's `peak_drive`);
/// - `excursion`: its largest distance from its first value, max |x(t) - x(0)|;
/// - `settle`: its settle time in s (summary.json's `settle_time_s`; NaN when it does not move
///   or does not settle within the run).
struct SweepMetric {
  std::string column, statistic;
  std::string name() const { return column + ":" + statistic; }
};

/// Parses `COLUMN:min|max|final|peak|excursion|settle`; throws InputError naming `field`.
SweepMetric parse_sweep_metric(const std::string& field, const std::string& text);

struct SweepSpec {
  std::string file;                 ///< the scenario file
  std::string text;                 ///< or, when `file` is empty, the scenario's YAML text (with a
                                    ///< file: its text, read once for every run)
  std::vector<std::string> sets;    ///< --set overrides applied to every run
  std::vector<ParameterAxis> grid;  ///< the full grid of their values, first axis slowest
  /// Random axes, `samples` draws of each at every grid point (random_axis.hpp), from `seed`;
  /// Latin hypercube strata with `latin_hypercube`.
  std::vector<RandomAxis> random;
  std::size_t samples = 1;
  std::uint64_t seed = 1;
  bool latin_hypercube = false;
  /// Keep the scenario's own noise and sea seeds in every run (common random numbers). Without
  /// it, each run's seeds are drawn from `seed` and the run's index (run_seed), and its `set`
  /// records them.
  bool fixed_seeds = false;
  std::vector<SweepMetric> metrics;  ///< the figures' columns (add_standard_metrics puts the
                                     ///< standard ones first)
  /// Time series kept (timeseries.csv and summary.json in `keep_folder`/run-<index>/): the
  /// runs with index below `keep_first`, and those whose row makes `keep_if` non-zero (a
  /// muparser expression over sweep_keep_variables, e.g. `failed || min_normal_N < 50`).
  std::size_t keep_first = 0;
  std::string keep_if;
  std::string keep_folder;
  int threads = 0;                               ///< workers (0: every core)
  const std::atomic<bool>* interrupt = nullptr;  ///< stops the sweep: runs not done are left out
  /// Every field named `seed` in the scenario as `sets` builds it, found by add_standard_metrics
  /// from the load it makes anyway (so that sweep_seed_paths need not load it again); none: not
  /// yet looked for.
  std::optional<std::vector<std::string>> seed_fields;
};

/// One run of the sweep.
struct SweepRow {
  std::size_t run = 0;            ///< its index (grid point slowest, then the sample)
  std::vector<double> values;     ///< the grid's values for it, then the random axes'
  std::string set;                ///< the exact `--set` arguments that reproduce it alone
  std::string status;             ///< completed, stopped (a stop_when), failed, invalid
  std::string message;            ///< why it failed or was invalid
  double end_time = 0.0;          ///< s, the last sample's time
  double first_event_time = 0.0;  ///< s (NaN: none)
  std::string first_event;        ///< "<contact> <kind>"
  double min_normal = 0.0;        ///< N, the supports' (every contact's if none): NaN if none
  double friction_needed = 0.0;   ///< the largest over every contact (NaN: none)
  double energy_residual = 0.0;   ///< J, the largest |residual| of the work-energy balance
  double wall_time = 0.0;         ///< s
  std::vector<double> metrics;    ///< SweepSpec::metrics, in order (NaN: not recorded)
};

/// Puts a row's standard figures before `spec.metrics`, for the scenario as `spec.sets` builds
/// it: each body angle's settle time, largest excursion and final value (`th1:settle`,
/// `th1:excursion`, `th1:final`), then each driven coordinate's peak drive load
/// (`base.beta.drive:peak`), all as summary.json gives them. A metric asked for that is one of
/// them is kept once, in the standard's place. Throws InputError, naming `field` and the columns
/// there are, for a metric of a column the runs do not record. The command line and Python do
/// this before a sweep. (A scenario that does not load is not checked: every row says why.)
/// It also fills `spec.seed_fields` from the same load.
void add_standard_metrics(SweepSpec& spec, const std::string& field = "--metrics");

/// Rows in grid order; runs in `done` (indices) are skipped, and runs an interrupt stopped are
/// left out. `progress(done, total)` is called after each run, from the worker that finished it.
/// Throws InputError when every run is invalid (a grid path that does not exist, an unknown
/// metric column), with the first run's message.
/// `finished(row)` is called with each row as its run finishes, from its worker.
std::vector<SweepRow> run_sweep(const SweepSpec& spec,
                                const std::set<std::size_t>& done = {},
                                const std::function<void(std::size_t, std::size_t)>& progress = {},
                                const std::function<void(const SweepRow&)>& finished = {});

/// Runs a sweep's runs in batches: all of them at once (run_sweep), or chunk by chunk for a
/// caller that hands them out itself (the MPI sweep). What every run shares (the file's text, the
/// seeds' paths, the Latin hypercube's strata, the parsed document every worker reads) is
/// prepared once, not once a batch.
///
/// Each worker thread keeps, from one run to the next, the system its last run built (the model,
/// the contacts, the controllers) and a Simulator on it, whose workspaces and integrator are
/// reset for each run, not made again. A run whose overrides differ from that run's only in the
/// `initial` section (a sweep of the start) builds its start on the kept system; any other
/// builds its own (an axis of a gain, a mass, a seed changes what the system is). Either way a
/// row holds what `sepdyn run` with the row's `--set` gives, bit for bit.
class SweepRunner {
 public:
  explicit SweepRunner(const SweepSpec& spec);
  ~SweepRunner();
  SweepRunner(const SweepRunner&) = delete;
  SweepRunner& operator=(const SweepRunner&) = delete;
  /// The given runs (indices below sweep_size) on the worker pool, in the order given; runs an
  /// interrupt stopped are left out. `finished_one(row)` is called after each, from its worker.
  /// One batch at a time.
  std::vector<SweepRow> run(const std::vector<std::size_t>& runs,
                            const std::function<void(const SweepRow&)>& finished_one = {});
  /// The systems the workers have built so far: one a worker while the runs change only their
  /// start, one a run otherwise.
  std::size_t systems_built() const;

 private:
  struct Shared;
  std::unique_ptr<Shared> shared_;
};

/// The `--set` paths of the scenario's seeds (its sensory noise, its seas) that a sweep draws per
/// run: every field named `seed` in the resolved scenario, but those an axis or a `--set` fixes.
/// Empty with `fixed_seeds`, or when the scenario does not load.
std::vector<std::string> sweep_seed_paths(const SweepSpec& spec);

/// The names `keep_if` may use: `run`; each axis's path with every character but letters and
/// digits as `_` (controller.kp: `controller_kp`); `completed`, `stopped`, `failed` (failed or
/// invalid) and `event` (any contact event), each 1 or 0; `end_time_s`, `first_event_time_s`,
/// `min_normal_N`, `friction_needed`, `energy_residual_J` (NaN when none: every comparison with
/// it is false); each metric as `column_statistic` (th1:max: `th1_max`).
std::vector<std::string> sweep_keep_variables(const SweepSpec& spec);

/// Throws InputError for a sweep without axes or samples, or with a `keep_if` that is not a
/// valid expression over sweep_keep_variables (naming --keep-if and the variables).
void check_sweep(const SweepSpec& spec);

/// Throws InputError when all `expected` runs came back and every one is invalid (a grid path
/// that does not exist), with the first run's message.
void check_not_all_invalid(const std::vector<SweepRow>& rows, std::size_t expected);

/// Number of runs: the grid's points times the samples.
std::size_t sweep_size(const SweepSpec& spec);

/// Writes a whole sweep.csv at once: run, the grid's paths, status and the metrics, the message
/// and the set. (A sweep itself writes its table row by row: SweepCsv.)
void write_sweep_csv(const SweepSpec& spec,
                     const std::vector<SweepRow>& rows,
                     const std::string& path);

/// Throws InputError when an earlier sweep.csv at `path` has other columns than `spec`'s table
/// (another sweep's: other axes or metrics), naming both headers. Nothing to check when there is
/// none.
void check_resumable(const SweepSpec& spec, const std::string& path);

/// The run indices an earlier sweep.csv holds (for --resume); empty if it does not exist. A last
/// line without its line break (a sweep killed while writing it) is not a row.
std::set<std::size_t> runs_in_sweep_csv(const std::string& path);

/// sweep.csv as a sweep writes it: each row appended and flushed as its run finishes, so that a
/// sweep killed outright (not only interrupted) keeps every run it finished, then the table put
/// in run order at the end. Rows may be added from several threads.
class SweepCsv {
 public:
  /// A new table with its header; with `resume`, the rows an earlier sweep.csv at `path` holds
  /// (less a last line cut short), or a new table if there is none.
  SweepCsv(const SweepSpec& spec, std::string path, bool resume);
  void add(const SweepRow& row);
  /// Sorts the rows by run (their text unchanged), through a file beside the table.
  void put_in_run_order();

 private:
  std::string path_;
  std::ofstream file_;
  std::mutex lock_;
};

}  // namespace sepdyn
