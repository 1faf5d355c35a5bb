// Sweep throughput (issue 19's targets: 1500 runs/s on 2 cores, 90 % scaling): paper case 1
// (10 s, summary metrics only) over a grid of 64 gains, on 1 and 2 worker threads, against one
// run's simulation alone; the per-run overhead is the difference. Over MPI ranks (when built), as
// whole `mpirun -np R sepdyn sweep` processes of 1024 runs, one thread each. Real time throughout.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "spawn_process.hpp"
#include <benchmark/benchmark.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/sim/simulate.hpp"
#include "sepdyn/study/sweep.hpp"

namespace sepdyn {
namespace {

const std::string kCase1 = std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml";

// 64 runs of case 1 along `axis` on state.range(0) workers, with the row the command writes
void time_sweep(benchmark::State& state, const char* axis, std::vector<std::string> sets = {}) {
  SweepSpec spec;
  spec.file = kCase1;
  spec.sets = std::move(sets);
  spec.grid.push_back(parse_parameter_axis("grid", axis));
  spec.threads = static_cast<int>(state.range(0));
  add_standard_metrics(spec);
  std::size_t runs = 0;
  for (auto _ : state) runs += run_sweep(spec).size();
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
}

// a gain's axis: each run builds its system
void BM_SweepRuns(benchmark::State& state) {
  time_sweep(state, "controller.kp=300:700:64");
}
BENCHMARK(BM_SweepRuns)
    ->Name("Sweep/case1_64_runs/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// an axis of the start (the torso's initial rate, projected onto the contacts): each worker
// keeps its system and Simulator for all its runs
void BM_SweepStarts(benchmark::State& state) {
  time_sweep(state, "initial.qd.th1=-0.3:0.3:64", {"initial.project=true"});
}
BENCHMARK(BM_SweepStarts)
    ->Name("Sweep/case1_64_starts/threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// one run's simulation alone, the scenario parsed once: the floor of a sweep's cost per run
void BM_RunAlone(benchmark::State& state) {
  const ScenarioFile file = load_scenario(kCase1);
  for (auto _ : state) benchmark::DoNotOptimize(run(file.scenario).trajectory.num_rows());
}
BENCHMARK(BM_RunAlone)->Name("Sweep/case1_simulation_alone")->Unit(benchmark::kMillisecond);

// the per-run overhead, part by part: the file read, parsed and built with one --set (what a
// run did before the spec stage), the spec read from text once and built (the build alone), and
// the summary of a finished run
void BM_LoadAndBuild(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(load_scenario(kCase1, {"controller.kp=500"}).scenario.q0[0]);
}
BENCHMARK(BM_LoadAndBuild)->Name("Sweep/case1_read_parse_build")->Unit(benchmark::kMicrosecond);

void BM_BuildFromSpec(benchmark::State& state) {
  const ScenarioSpec spec = load_scenario_spec(kCase1, {"controller.kp=500"});
  for (auto _ : state) benchmark::DoNotOptimize(build_scenario(spec).scenario.q0[0]);
}
BENCHMARK(BM_BuildFromSpec)->Name("Sweep/case1_build_from_spec")->Unit(benchmark::kMicrosecond);

// what a sweep's worker does for each run: a copy of the document parsed once, read and built
void BM_BuildFromParsed(benchmark::State& state) {
  std::ifstream in(kCase1);
  const ParsedScenario parsed(std::string(std::istreambuf_iterator<char>(in), {}), kCase1);
  for (auto _ : state) benchmark::DoNotOptimize(parsed.build({"controller.kp=500"}).scenario.q0[0]);
}
BENCHMARK(BM_BuildFromParsed)->Name("Sweep/case1_build_from_parsed")->Unit(benchmark::kMicrosecond);

// what a worker does for a run of a sweep of the start: the start built on its kept system
void BM_StartOnKeptSystem(benchmark::State& state) {
  std::ifstream in(kCase1);
  const ParsedScenario parsed(std::string(std::istreambuf_iterator<char>(in), {}), kCase1);
  const std::vector<std::string> sets = {"initial.project=true", "initial.qd.th1=0.1"};
  const std::shared_ptr<const System> kept = parsed.build(sets).scenario.system;
  for (auto _ : state) benchmark::DoNotOptimize(parsed.build(sets, kept).scenario.q0[0]);
}
BENCHMARK(BM_StartOnKeptSystem)
    ->Name("Sweep/case1_start_on_kept_system")
    ->Unit(benchmark::kMicrosecond);

void BM_Summary(benchmark::State& state) {
  const ScenarioFile file = load_scenario(kCase1);
  const SimulationResult r = run(file.scenario);
  for (auto _ : state) benchmark::DoNotOptimize(make_summary(file, r).size());
}
BENCHMARK(BM_Summary)->Name("Sweep/case1_summary")->Unit(benchmark::kMicrosecond);

#ifdef SEPDYN_MPIRUN
void BM_SweepOverMpi(benchmark::State& state) {
  const std::string ranks = std::to_string(state.range(0));
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_mpi_sweep_bench";
  std::vector<std::string> args = {SEPDYN_MPIRUN,
                                   "--oversubscribe",
                                   "-np",
                                   ranks,
                                   SEPDYN_CLI,
                                   "sweep",
                                   kCase1,
                                   "--grid",
                                   "controller.kp=300:700:1024",
                                   "--threads",
                                   "1",
                                   "-q",
                                   "--force",
                                   "-o",
                                   dir.string()};
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  for (auto _ : state) bench::run_process(args);
  state.counters["runs_per_s"] = benchmark::Counter(
      1024.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepOverMpi)
    ->Name("Sweep/mpi_1024_runs/ranks")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
#endif

}  // namespace
}  // namespace sepdyn
