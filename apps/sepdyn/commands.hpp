#pragma once
// The sepdyn commands; each returns the process's exit code.

#include <cstdint>
#include <string>
#include <vector>

#include "command_support.hpp"

#include "sepdyn/study/reduction.hpp"

namespace cli {

int run(const std::string& file,
        const OutputFolder& output,
        const std::vector<std::string>& sets,
        bool quiet,
        bool allow_large = false);

int check(const std::string& file, const std::vector<std::string>& sets, bool allow_large);

int compare(const std::string& file,
            const OutputFolder& output,
            const std::vector<std::string>& sets,
            const sepdyn::ReductionGrid& grid,
            bool quiet);

struct AnalyzeOptions {
  std::vector<std::string> outputs;    // signals for C and D (empty: support forces and cop_x)
  std::string design;                  // "" or "lqr"
  double q = 1.0, r = 1e-4;            // LQR weights on [xi, xid] and on the inputs
  std::vector<std::string> actuators;  // LQR inputs (empty: all)
  bool basin = true;
  std::string basin_x, basin_y;    // "q.NAME=MIN:MAX:COUNT" (empty: defaults)
  double basin_horizon = 0.0;      // s (0: from the predicted settling time)
  int threads = 0;                 // basin map workers (0: every hardware thread)
  std::string along;               // "PATH=a:b:n": stability along a parameter instead
  double delay_max = 0.0;          // s: the delay margin's scan (0: 5x the longest delay)
  std::vector<std::string> chart;  // two "PATH=a:b:n": a stability chart instead
  bool quiet = false;
};

int analyze(const std::string& file,
            const OutputFolder& output,
            const std::vector<std::string>& sets,
            const AnalyzeOptions& options);

struct SweepOptions {
  std::vector<std::string> grid;    // PATH=FROM:TO:COUNT, one per axis
  std::vector<std::string> random;  // PATH=DIST, one per random axis
  long long samples = 0;            // draws of the random axes (0: 1, or 100 with --random)
  std::uint64_t seed = 1;
  bool lhs = false;
  std::vector<std::string> metrics;  // COLUMN:STATISTIC, besides the standard figures
  int threads = 0;                   // 0: every core
  bool resume = false, quiet = false;
  bool fixed_seeds = false;  // keep the scenario's noise and sea seeds in every run
  long long keep = 0;        // time series of the first runs, into <folder>/runs/run-<i>/
  std::string keep_if;       // and of the runs whose row makes this non-zero
};

int sweep(const std::string& file,
          const OutputFolder& output,
          const std::vector<std::string>& sets,
          const SweepOptions& options);

// a study file (sepdyn/io/study_file.hpp): every run into <folder>/<label>/, then their overlay
int run_study(const std::string& file,
              const std::string& text,
              const OutputFolder& output,
              const std::vector<std::string>& sets,
              bool quiet,
              bool allow_large);
int check_study(const std::string& file,
                const std::string& text,
                const std::vector<std::string>& sets,
                bool allow_large);

// one report over several runs' folders (their timeseries.csv and summary.json)
int report(const std::vector<std::string>& folders,
           const std::string& output,
           bool force,
           bool quiet);

}  // namespace cli
