// `sepdyn run examples/paper/case2.yaml -o DIR --quiet --force` as a whole process (start,
// file, run, the three outputs, exit), against the process start alone (`sepdyn --help`). With
// `WholeRun/case2_simulation` these give issue 20's measure: the whole process within twice the
// simulation plus the process start. Real time: the outputs are written on two threads.

#include <filesystem>
#include <string>

#include "spawn_process.hpp"
#include <benchmark/benchmark.h>

namespace {

using sepdyn::bench::run_process;

void BM_ProcessStart(benchmark::State& state) {
  for (auto _ : state) run_process({SEPDYN_CLI, "--help"});
}
BENCHMARK(BM_ProcessStart)
    ->Name("WholeProcess/start_help")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WholeProcess(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "sepdyn_whole_process_bench";
  for (auto _ : state) {
    run_process({SEPDYN_CLI, "run", std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case2.yaml",
                 "-o", dir.string(), "--quiet", "--force"});
  }
}
BENCHMARK(BM_WholeProcess)
    ->Name("WholeProcess/case2_run_all_outputs")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
