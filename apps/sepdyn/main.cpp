// The sepdyn command.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/csv.hpp"
#include "sepdyn/sim/paper_cases.hpp"

namespace {

// exit codes
constexpr int kOk = 0;
constexpr int kInputError = 2;
constexpr int kSimulationFailed = 3;

struct BuiltIn {
  const char* name;
  const char* description;
  int paper_case;
};
constexpr BuiltIn kBuiltIns[] = {
    {"paper-case1", "paper case 1: double support, platform spinning at betad = 1 rad/s, 10 s", 1},
    {"paper-case2", "paper case 2: double support, betad = sin(pi t), 10 s", 2},
};

sepdyn::Scenario builtin(const std::string& name) {
  for (const auto& b : kBuiltIns) {
    if (name == b.name) return sepdyn::paper_double_support_case(b.paper_case);
  }
  std::string known;
  for (const auto& b : kBuiltIns) known += std::string(known.empty() ? "" : ", ") + b.name;
  throw sepdyn::InputError("--builtin = '" + name + "': unknown scenario (known: " + known + ")");
}

int run(const std::string& name, const std::string& out_dir, bool quiet) {
  sepdyn::Scenario scenario = builtin(name);
  if (!quiet) std::cerr << "sepdyn: running " << scenario.description << "\n";
  const sepdyn::SimulationResult result = sepdyn::run(scenario);
  std::filesystem::create_directories(out_dir);
  const std::string csv = (std::filesystem::path(out_dir) / "timeseries.csv").string();
  sepdyn::write_csv(result.trajectory, csv);
  const auto& tr = result.trajectory;
  if (tr.num_rows() > 0) {
    const std::size_t last = tr.num_rows() - 1;
    std::printf("t = %.3f s  th1 = %.6f rad\n", tr.at(last, "time"), tr.at(last, "th1"));
    for (const auto& c : scenario.system->contacts()) {
      const std::string& n = c.spec.name;
      std::printf("%s: shear = %.3f N  normal = %.3f N\n", n.c_str(), tr.at(last, n + ".shear"),
                  tr.at(last, n + ".normal"));
    }
  }
  if (!quiet) {
    std::cerr << "sepdyn: " << tr.num_rows() << " samples written to " << csv << " ("
              << result.stats.steps << " steps, " << result.stats.rhs_evaluations
              << " right-hand sides, " << result.wall_time * 1e3 << " ms)\n";
  }
  if (!result.completed) {
    std::cerr << "sepdyn: simulation failed " << result.error
              << "; the samples recorded before the failure are kept in " << csv << "\n";
    return kSimulationFailed;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sepdyn: dynamics of separable coupled rigid-body systems"};
  app.require_subcommand(1);
  std::string name = "paper-case1", out_dir = "out";
  bool quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario and write its time series");
  run_cmd->add_option("--builtin", name, "built-in scenario to run (see `sepdyn list`)")
      ->capture_default_str();
  run_cmd->add_option("-o,--output", out_dir, "output folder")->capture_default_str();
  run_cmd->add_flag("-q,--quiet", quiet, "print only the final values");
  run_cmd->footer(
      "Example:\n  sepdyn run                      # paper case 1 into out/\n"
      "  sepdyn run --builtin paper-case2 -o out/case2");
  auto* list_cmd = app.add_subcommand("list", "list the built-in scenarios");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*list_cmd) {
      for (const auto& b : kBuiltIns) std::printf("%-14s %s\n", b.name, b.description);
      return kOk;
    }
    return run(name, out_dir, quiet);
  } catch (const sepdyn::InputError& e) {
    std::cerr << "sepdyn: error: " << e.what() << "\n";
    return kInputError;
  } catch (const std::exception& e) {
    std::cerr << "sepdyn: error: " << e.what() << "\n";
    return kSimulationFailed;
  }
}
