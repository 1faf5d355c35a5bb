// A whole `sepdyn run examples/paper/case2.yaml` in process against its simulation alone: the
// file read and validated, the run, and the three outputs written (timeseries.csv,
// summary.json, report.html). The process start is not in it (`sepdyn --help` measures that).

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "sepdyn/io/run_outputs.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {
namespace {

const std::string kCase2 = std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case2.yaml";

std::string scratch_folder() {
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_whole_run_bench";
  std::filesystem::create_directories(dir);
  return dir.string();
}

void BM_WholeRun(benchmark::State& state) {
  const std::string dir = scratch_folder();
  for (auto _ : state) {
    const ScenarioFile file = load_scenario(kCase2);
    const SimulationResult result = run(file.scenario);
    benchmark::DoNotOptimize(write_outputs(file, result, dir));
  }
}
BENCHMARK(BM_WholeRun)
    ->Name("WholeRun/case2_file_run_outputs")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // the outputs are written on two threads

void BM_SimulationAlone(benchmark::State& state) {
  const ScenarioFile file = load_scenario(kCase2);
  for (auto _ : state) benchmark::DoNotOptimize(run(file.scenario).trajectory.num_rows());
}
BENCHMARK(BM_SimulationAlone)->Name("WholeRun/case2_simulation")->Unit(benchmark::kMillisecond);

void BM_Outputs(benchmark::State& state, bool csv, bool summary, bool report) {
  const std::string dir = scratch_folder();
  ScenarioFile file = load_scenario(kCase2);
  file.outputs = {csv, summary, report};
  const SimulationResult result = run(file.scenario);
  for (auto _ : state) benchmark::DoNotOptimize(write_outputs(file, result, dir));
}
BENCHMARK_CAPTURE(BM_Outputs, csv, true, false, false)
    ->Name("WholeRun/case2_write_csv")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Outputs, summary, false, true, false)
    ->Name("WholeRun/case2_write_summary")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Outputs, report, false, false, true)
    ->Name("WholeRun/case2_write_report")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sepdyn
