// The sepdyn command line: run, check, list, compare and analyze scenarios.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string_view>
#include <utility>

#include "builtin_scenarios.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "heap_pages.hpp"
#include <CLI/CLI.hpp>

#include "sepdyn/common/error.hpp"

int main(int argc, char** argv) {
  // a sweep's and a chart's workers allocate as they go: each keeps a heap of its own
  const std::string_view subcommand = argc > 1 ? argv[1] : "";
  cli::prefer_huge_heap_pages(/*one_heap=*/subcommand != "sweep" && subcommand != "analyze");
  CLI::App app{"sepdyn: dynamics of separable coupled rigid-body systems"};
  app.require_subcommand(1);
  // a usage error reads as sepdyn's other errors do (subcommands inherit this)
  app.failure_message([](const CLI::App* command, const CLI::Error& e) {
    const auto chosen = command->get_subcommands();
    return "sepdyn: error: " + std::string(e.what()) + "\nRun 'sepdyn " +
           (chosen.empty() ? "" : chosen.front()->get_name() + " ") +
           "--help' for more information.\n";
  });
  std::string file;
  cli::OutputFolder output;
  std::vector<std::string> sets;
  bool quiet = false, allow_large = false;
  auto* run_cmd =
      app.add_subcommand("run", "run a scenario; write timeseries.csv, summary.json, report.html");
  run_cmd->add_option("file", file, "scenario file (default: the built-in paper case 1)");
  run_cmd->add_option("-o,--output", output.path, "output folder (default: out/<scenario name>)");
  run_cmd->add_flag("--force", output.force,
                    "replace the results of an earlier run in the folder (sepdyn's files only)");
  run_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  run_cmd->add_flag("-q,--quiet", quiet, "print only the final values");
  run_cmd->add_flag("--allow-large", allow_large,
                    "record more than 10^6 samples (every sample stays in memory)");
  auto* check_cmd = app.add_subcommand("check", "validate a scenario file without running it");
  check_cmd->add_option("file", file, "scenario file")->required();
  check_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  check_cmd->add_flag("--allow-large", allow_large, "accept more than 10^6 samples, as run does");
  auto* compare_cmd = app.add_subcommand("compare",
                                         "validate the reduction: the base prescribed, then "
                                         "dynamic over a grid of inertias and servo gains");
  sepdyn::ReductionGrid grid;
  compare_cmd->add_option("file", file, "scenario file")->required();
  compare_cmd->add_option("-o,--output", output.path,
                          "output folder (default: out/<scenario name>-compare)");
  compare_cmd->add_flag(
      "--force", output.force,
      "replace the results of an earlier run in the folder (sepdyn's files only)");
  compare_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  compare_cmd->add_option("--inertias", grid.inertias, "platform inertias (kg m^2 or kg)")
      ->delimiter(',');
  compare_cmd->add_option("--gains", grid.gains, "servo gains (N m/rad or N/m)")->delimiter(',');
  compare_cmd->add_flag("-q,--quiet", quiet, "print only the table");
  auto* analyze_cmd = app.add_subcommand(
      "analyze",
      "equilibrium, linearisation in the contact mode's minimal coordinates, eigenvalues");
  analyze_cmd->add_option("file", file, "scenario file (default: the built-in paper case 1)");
  analyze_cmd->add_option("-o,--output", output.path,
                          "output folder (default: out/<scenario name>-analyze)");
  analyze_cmd->add_flag(
      "--force", output.force,
      "replace the results of an earlier run in the folder (sepdyn's files only)");
  analyze_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  cli::AnalyzeOptions an;
  analyze_cmd
      ->add_option("--outputs", an.outputs,
                   "signals (timeseries.csv columns) for the output matrices C, D (default: the "
                   "support forces and cop_x)")
      ->delimiter(',');
  analyze_cmd->add_option("--design", an.design, "design a controller on the linearisation: lqr")
      ->check(CLI::IsMember({"lqr"}));
  analyze_cmd
      ->add_option("--q", an.q, "LQR state weight (Q = q I on the minimal coordinates and rates)")
      ->capture_default_str();
  analyze_cmd->add_option("--r", an.r, "LQR input weight (R = r I)")->capture_default_str();
  analyze_cmd->add_option("--actuators", an.actuators, "actuators the LQR may use (default: all)")
      ->delimiter(',');
  analyze_cmd->add_option("--basin-x", an.basin_x,
                          "basin map axis: q.NAME=MIN:MAX:COUNT (offset), qd.NAME=MIN:MAX:COUNT "
                          "(rate) or push.POINT.x=MIN:MAX:COUNT (impulse, N s; or .y) (default: "
                          "the freest coordinate)");
  analyze_cmd->add_option("--basin-y", an.basin_y,
                          "basin map axis (default: that coordinate's rate)");
  analyze_cmd->add_option(
      "--basin-horizon", an.basin_horizon,
      "simulated time per basin start, s (default: twice the predicted settling time)");
  analyze_cmd->add_flag("!--no-basin", an.basin, "skip the simulated basin map");
  analyze_cmd->add_option("--along", an.along,
                          "stability along a parameter, PATH=FROM:TO:COUNT (any --set path): "
                          "the eigenvalues at each value and every crossing of the imaginary "
                          "axis, located to 1e-7 relative");
  analyze_cmd->add_option("--chart", an.chart,
                          "a stability chart over two fields, PATH=FROM:TO:COUNT given twice (x, "
                          "then y): the rightmost root at every grid point");
  analyze_cmd->add_option("--delay-max", an.delay_max,
                          "delayed feedback: the longest delay the delay margin's scan reaches, s "
                          "(default: 5 times the scenario's)");
  analyze_cmd->add_option("--threads", an.threads, "basin map workers (default: every core)");
  analyze_cmd->add_flag("-q,--quiet", an.quiet, "no progress");
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "run a scenario over a grid of field values; one row of sweep.csv per run");
  cli::SweepOptions sw;
  sweep_cmd->add_option("file", file, "scenario file")->required();
  sweep_cmd->add_option("-o,--output", output.path,
                        "output folder (default: out/<scenario name>-sweep)");
  sweep_cmd->add_flag("--force", output.force, "replace an earlier sweep's results in the folder");
  sweep_cmd->add_option("--set", sets, "override a field for every run: key.path=value");
  sweep_cmd->add_option("--grid", sw.grid,
                        "an axis of the grid, PATH=FROM:TO:COUNT (any --set path; repeatable: the "
                        "full grid of all axes is run)");
  sweep_cmd->add_option("--random", sw.random,
                        "a random axis, PATH=uniform:A:B, normal:MEAN:SD, lognormal:MU:SIGMA or "
                        "list:V1,V2,... (repeatable; drawn --samples times at every grid point)");
  sweep_cmd->add_option("--samples", sw.samples, "draws of the random axes (default 100)");
  sweep_cmd->add_option("--seed", sw.seed, "the random axes' seed (default 1)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            // CLI11 would wrap a negative number around into the unsigned seed
            return text.find('-') == std::string::npos
                       ? std::string()
                       : "must be a whole number from 0 to 2^64 - 1, not " + text;
          },
          "SEED"));
  sweep_cmd->add_flag("--lhs", sw.lhs,
                      "Latin hypercube: each random axis's draws one in each of its equal-"
                      "probability strata");
  sweep_cmd
      ->add_option(
          "--metrics", sw.metrics,
          "columns besides the standard figures: COLUMN:min|max|final|peak|excursion|settle")
      ->delimiter(',');
  sweep_cmd->add_option("--threads", sw.threads, "workers (default: every core)");
  sweep_cmd->add_option("--keep", sw.keep,
                        "keep the time series of the first N runs (in <folder>/runs/run-<i>/)");
  sweep_cmd->add_option("--keep-if", sw.keep_if,
                        "keep the time series of the runs whose row makes EXPR non-zero, e.g. "
                        "'failed || min_normal_N < 50' (docs/sweeps.md)");
  sweep_cmd->add_flag("--fixed-seeds", sw.fixed_seeds,
                      "keep the scenario's noise and sea seeds in every run (default: each run "
                      "draws its own from --seed and its index)");
  sweep_cmd->add_flag("--resume", sw.resume, "skip the runs the folder's sweep.csv already has");
  sweep_cmd->add_flag("-q,--quiet", sw.quiet, "no progress");
  auto* report_cmd = app.add_subcommand(
      "report",
      "one report over several runs' folders: their signals overlaid, their summaries compared");
  std::vector<std::string> folders;
  report_cmd
      ->add_option("folders", folders, "run folders (each with timeseries.csv and summary.json)")
      ->required();
  std::string report_path;
  report_cmd->add_option("-o,--output", report_path,
                         "the page to write (default: overlay.html beside the first folder)");
  report_cmd->add_flag("--force", output.force, "replace the page if it exists");
  report_cmd->add_flag("-q,--quiet", quiet, "print only the comparison");
  auto* list_cmd = app.add_subcommand("list", "list the built-in models and example scenarios");
  // after the subcommands, which would copy it: each has its own examples (CLI11 copies a
  // parent's footer into the subcommands made after it is set)
  app.footer(
      "Examples:\n"
      "  sepdyn run                                   paper case 1 (built in) into "
      "out/paper-case1/\n"
      "  sepdyn run examples/paper/case3.yaml -o out/case3\n"
      "  sepdyn run examples/paper/case1.yaml --set controller.kp=600\n"
      "  sepdyn check examples/paper/case2.yaml\n"
      "  sepdyn compare examples/paper/case1.yaml -o out/reduction\n"
      "  sepdyn analyze examples/paper/case3.yaml\n"
      "  sepdyn analyze examples/paper/case3.yaml --design lqr --actuators u12,u13,u23\n"
      "  sepdyn analyze examples/paper/case1.yaml --basin-x q.th1=-0.6:0.6:31 --basin-y "
      "qd.th1=-3:3:31\n"
      "  sepdyn analyze examples/paper/case3.yaml --basin-x push.head.x=-100:100:21 --basin-y "
      "push.hip.x=-100:100:21\n"
      "  sepdyn report out/case1 out/case1-kp600 -o out/overlay.html\n"
      "  sepdyn list\n"
      "Exit codes: 0 ok, 2 invalid input, 3 simulation failed (recorded samples kept) or nothing "
      "to "
      "analyse (no equilibrium), 4 internal "
      "error");
  const char* exit_codes =
      "Exit codes: 0 ok, 2 invalid input, 3 simulation failed (recorded samples kept) or nothing "
      "to analyse (no equilibrium), 4 internal error\n";
  const auto examples = [&](CLI::App* command, const std::string& lines) {
    command->footer("Examples:\n" + lines + exit_codes);
  };
  examples(run_cmd,
           "  sepdyn run                                   paper case 1 (built in) into "
           "out/paper-case1/\n"
           "  sepdyn run examples/paper/case3.yaml -o out/case3\n"
           "  sepdyn run examples/paper/case1.yaml --set controller.kp=600\n");
  examples(check_cmd, "  sepdyn check examples/paper/case2.yaml\n");
  examples(compare_cmd, "  sepdyn compare examples/paper/case1.yaml -o out/reduction\n");
  examples(analyze_cmd,
           "  sepdyn analyze examples/paper/case3.yaml\n"
           "  sepdyn analyze examples/paper/case3.yaml --design lqr --actuators u12,u13,u23\n"
           "  sepdyn analyze examples/paper/case1.yaml --basin-x q.th1=-0.6:0.6:31 --basin-y "
           "qd.th1=-3:3:31\n"
           "  sepdyn analyze examples/standing/delayed-pendulum.yaml --chart "
           "controller.gains[0].kp=500:2500:21 --chart controller.gains[0].kd=0:800:21\n");
  examples(
      sweep_cmd,
      "  sepdyn sweep examples/paper/case1.yaml --grid controller.kp=200:800:7 -o out/kp-sweep\n");
  examples(report_cmd,
           "  sepdyn run examples/paper/case1.yaml -o out/case1\n"
           "  sepdyn run examples/paper/case1.yaml --set controller.kp=600 -o out/case1-kp600\n"
           "  sepdyn report out/case1 out/case1-kp600 -o out/overlay.html\n");
  examples(list_cmd, "  sepdyn list\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are successes; every usage error is invalid input (exit 2), not
    // CLI11's own codes
    if (app.get_subcommands().empty() && !subcommand.empty() && subcommand[0] != '-') {
      // CLI11 would say only that a subcommand is required
      std::string names;
      for (const CLI::App* c : std::as_const(app).get_subcommands({}))
        names += (names.empty() ? "" : ", ") + c->get_name();
      std::cerr << "sepdyn: error: '" << subcommand
                << "' is not a command (expected one of: " << names
                << ")\nRun 'sepdyn --help' for more information.\n";
      return cli::kInputError;
    }
    const int code = app.exit(e);
    return code == 0 ? cli::kOk : cli::kInputError;
  }
  try {
    // ranges, in sepdyn's words (CLI11's own checks print their bounds as 300-digit numbers)
    if (*analyze_cmd) {
      sepdyn::check_input(std::isfinite(an.basin_horizon) && an.basin_horizon >= 0.0,
                          "--basin-horizon", an.basin_horizon,
                          "must be >= 0 s (0: twice the predicted settling time)");
      sepdyn::check_input(
          !analyze_cmd->count("--delay-max") || (std::isfinite(an.delay_max) && an.delay_max > 0.0),
          "--delay-max", an.delay_max, "must be > 0 s");
      sepdyn::check_input(an.threads >= 0, "--threads", an.threads, "must be >= 0 (0: every core)");
    }
    if (*sweep_cmd) {
      sepdyn::check_input(!sweep_cmd->count("--samples") || sw.samples >= 1, "--samples",
                          sw.samples, "must be at least 1");
      sepdyn::check_input(sw.threads >= 0, "--threads", sw.threads, "must be >= 0 (0: every core)");
      sepdyn::check_input(sw.keep >= 0, "--keep", sw.keep, "must be >= 0 (runs kept)");
    }
    if (*list_cmd) {
      std::printf(
          "built-in models (model: {builtin: NAME}):\n"
          "  paper-biped          the paper's three-link biped on a rotating platform\n"
          "  human-sagittal       a person from height and mass (Winter's table): foot, shank, "
          "thigh, trunk\n"
          "  human-frontal        a person in the frontal plane: trunk, two legs and feet\n"
          "  skateboard-frontal   a skateboard's roll with lean steering and a rigid rider "
          "(Hubbard)\n");
      std::printf("example scenarios (built in; files under examples/):\n");
      for (const auto& s : sepdyn::builtin::scenarios())
        std::printf("  %-28s %s\n", s.path, s.description);
      return cli::kOk;
    }
    if (*check_cmd) return cli::check(file, sets, allow_large);
    if (*compare_cmd) return cli::compare(file, output, sets, grid, quiet);
    if (*analyze_cmd) return cli::analyze(file, output, sets, an);
    if (*sweep_cmd) return cli::sweep(file, output, sets, sw);
    if (*report_cmd) return cli::report(folders, report_path, output.force, quiet);
    return cli::run(file, output, sets, quiet, allow_large);
  } catch (const sepdyn::InputError& e) {
    std::cerr << "sepdyn: error: " << e.what() << "\n";
    return cli::kInputError;
  } catch (const sepdyn::SimulationError& e) {
    // an analysis that needs a simulation or an equilibrium the scenario does not have
    std::cerr << "sepdyn: error: " << e.what() << "\n";
    return cli::kSimulationFailed;
  } catch (const std::exception& e) {
    std::cerr << "sepdyn: internal error: " << e.what() << "\n";
    return cli::kInternalError;
  }
}
