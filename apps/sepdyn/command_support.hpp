#pragma once
// What every sepdyn command shares: exit codes, loading a scenario, progress on stderr.

#include <atomic>
#include <chrono>
#include <string>
#include <vector>

#include "sepdyn/io/scenario_file.hpp"

namespace cli {

// exit codes
constexpr int kOk = 0;
constexpr int kInputError = 2;
constexpr int kSimulationFailed = 3;
constexpr int kInternalError = 4;

/// The spec of the scenario file (or of the default scenario when `file` is empty), --set applied.
sepdyn::ScenarioSpec load_spec(const std::string& file, const std::vector<std::string>& overrides);

// the scenario file (empty: the built-in default) with --set overrides
sepdyn::ScenarioFile load(const std::string& file, const std::vector<std::string>& overrides);

// the scenario's text (empty: the built-in default)
std::string scenario_text(const std::string& file);

// -o and --force as given
struct OutputFolder {
  std::string path;  // empty: out/<scenario name><suffix>
  bool force = false;
};

// the folder a command writes, made ready for it (sepdyn::prepare_output_folder): -o, or
// out/<scenario name><suffix> (the name with anything but letters, digits, '.', '_' and '-'
// replaced by '-')
std::string results_folder(const OutputFolder& folder,
                           const sepdyn::ScenarioFile& scenario,
                           const char* suffix);

// SIGINT and SIGTERM from now on set the returned flag (a lock-free atomic, safe to set in a
// handler) instead of ending the process: the command stops its work and writes what it has
const std::atomic<bool>& handle_interrupts();
// the signal that set it (0: none)
int interrupting_signal();

// prints progress on stderr once a run has taken more than a second
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}
  void operator()(double t, double end) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250))
      return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\rsepdyn: t = %.2f / %.2f s (%3.0f %%)", t, end, 100.0 * t / end);
  }
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool quiet_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace cli
