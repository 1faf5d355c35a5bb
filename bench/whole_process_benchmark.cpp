// `sepdyn run examples/paper/case2.yaml -o DIR --quiet --force` as a whole process (start,
// file, run, the three outputs, exit), against the process start alone (`sepdyn --help`). With
// `WholeRun/case2_simulation` these give issue 20's measure: the whole process within twice the
// simulation plus the process start. Real time: the outputs are written on two threads.

#include <spawn.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <sys/wait.h>

extern char** environ;

namespace {

void run_process(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", 1, 0);  // O_WRONLY
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (failed || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("benchmark: '" + args[0] + " " + args[1] + "' failed");
}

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
