#pragma once
// A whole process for the benchmarks that time one (whole_process_benchmark.cpp,
// sweep_benchmark.cpp): started with posix_spawn, its stdout to /dev/null, waited for; throws
// unless it exits 0.

#include <fcntl.h>
#include <spawn.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>

extern char** environ;

namespace sepdyn::bench {

inline void run_process(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (failed || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("benchmark: '" + args[0] + " " + args[1] + "' failed");
}

}  // namespace sepdyn::bench
