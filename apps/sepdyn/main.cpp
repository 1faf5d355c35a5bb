// The sepdyn command: run, check and list scenarios.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "builtin_scenarios.hpp"
#include <CLI/CLI.hpp>

#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/reduction.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/io/run_outputs.hpp"

namespace {

// exit codes
constexpr int kOk = 0;
constexpr int kInputError = 2;
constexpr int kSimulationFailed = 3;
constexpr int kInternalError = 4;

sepdyn::ScenarioFile load(const std::string& file, const std::vector<std::string>& overrides) {
  if (file.empty()) {
    const auto& d = sepdyn::builtin::scenarios().front();
    return sepdyn::parse_scenario(d.text, d.path, overrides);
  }
  return sepdyn::load_scenario(file, overrides);
}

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

int run(const std::string& file,
        const std::string& out_dir,
        const std::vector<std::string>& sets,
        bool quiet) {
  const sepdyn::ScenarioFile scenario = load(file, sets);
  if (!quiet)
    std::cerr << "sepdyn: running " << scenario.source << ": " << scenario.scenario.description
              << "\n";
  sepdyn::SimulationResult result;
  {
    Progress progress(quiet);
    result = sepdyn::run(scenario.scenario, std::ref(progress));
  }
  const auto written = sepdyn::write_outputs(scenario, result, out_dir);
  const auto& tr = result.trajectory;
  if (tr.num_rows() > 0) {
    const std::size_t last = tr.num_rows() - 1;
    const auto& model = scenario.scenario.system->model();
    std::printf("t = %.3f s", tr.at(last, "time"));
    for (int k = 0; k < model.num_body_coordinates(); ++k) {
      const auto& c = model.coordinates()[k];
      if (c.is_angle) std::printf("  %s = %.6f rad", c.name.c_str(), tr.at(last, c.name));
    }
    std::printf("\n");
    for (const auto& c : scenario.scenario.system->contacts()) {
      const std::string& n = c.spec.name;
      std::printf("%s: shear = %.3f N  normal = %.3f N\n", n.c_str(), tr.at(last, n + ".shear"),
                  tr.at(last, n + ".normal"));
    }
  }
  if (!quiet) {
    std::cerr << "sepdyn: " << tr.num_rows() << " samples (" << result.stats.steps << " steps, "
              << result.stats.rhs_evaluations << " right-hand sides, " << result.wall_time * 1e3
              << " ms); wrote";
    for (const auto& w : written) std::cerr << " " << w;
    std::cerr << "\n";
  }
  if (!result.completed) {
    std::cerr << "sepdyn: simulation failed " << result.error
              << "; the samples recorded before the failure are kept in " << out_dir << "\n";
    return kSimulationFailed;
  }
  return kOk;
}

int compare(const std::string& file,
            const std::string& out_dir,
            const std::vector<std::string>& sets,
            const sepdyn::ReductionGrid& grid,
            bool quiet) {
  if (file.empty()) throw sepdyn::InputError("compare: a scenario file is required");
  const auto start = std::chrono::steady_clock::now();
  const sepdyn::ReductionStudy study =
      sepdyn::compare_reduction(file, sets, grid, [&](double done, double total) {
        if (!quiet && isatty(2)) {
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::fprintf(stderr, "\rsepdyn: dynamic run %.0f / %.0f (%.1f s)", done, total, s);
          if (done == total) std::fprintf(stderr, "\n");
        }
      });
  const sepdyn::ScenarioFile scenario = sepdyn::load_scenario(file, sets);
  const sepdyn::SimulationResult prescribed = sepdyn::run(scenario.scenario);
  const nlohmann::json json = sepdyn::reduction_json(study);
  auto written = sepdyn::write_outputs(scenario, prescribed, out_dir, {{"compare", json}});
  const std::string csv = out_dir + "/compare.csv", js = out_dir + "/compare.json";
  sepdyn::write_reduction_csv(study, csv);
  std::ofstream(js) << json.dump(2) << "\n";
  std::printf("%12s %12s %16s %16s %14s %10s %10s\n", "inertia", "gain", "max_err_th_rad",
              "max_err_force_N", "tracking_err", "wall_s", "rhs_evals");
  for (const auto& r : study.rows) {
    std::printf("%12.3g %12.3g %16.3e %16.3e %14.3e %10.4f %10ld%s\n", r.inertia, r.gain,
                r.max_angle_error, r.max_force_error, r.tracking_error, r.wall_time,
                r.rhs_evaluations, r.completed ? "" : "  (failed)");
  }
  std::printf("prescribed: %.4f s, %ld right-hand sides\n", study.prescribed_wall_time,
              study.prescribed_rhs_evaluations);
  if (!quiet)
    std::cerr << "sepdyn: wrote " << csv << " " << js << " and " << out_dir << "/report.html\n";
  return kOk;
}

struct LqrOptions {
  std::string design;                  // "" or "lqr"
  double q = 1.0, r = 1e-4;            // weights on [xi, xid] and on the inputs
  std::vector<std::string> actuators;  // empty: all
};

std::string scenario_text(const std::string& file) {
  if (file.empty()) return sepdyn::builtin::scenarios().front().text;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int analyze(const std::string& file,
            const std::string& out_dir,
            const std::vector<std::string>& sets,
            const LqrOptions& lqr) {
  const sepdyn::ScenarioFile s = load(file, sets);
  const double t = s.scenario.simulation.start_time;
  if (s.disturbance_period > 0.0) {
    // a periodic disturbance has no equilibrium: Floquet multipliers of the periodic response
    const sepdyn::Floquet f = sepdyn::floquet(s.scenario, s.disturbance_period);
    std::printf(
        "%s: periodic disturbance (period %.4f s); Floquet multipliers of the periodic response\n"
        "in %ld minimal coordinates (|mu| < 1: stable):\n",
        s.source.c_str(), f.period, static_cast<long>(f.tangent.cols()));
    nlohmann::json mu = nlohmann::json::array();
    for (Eigen::Index i = 0; i < f.multipliers.size(); ++i) {
      std::printf("  %12.6f %+12.6fi   |mu| = %.6f\n", f.multipliers[i].real(),
                  f.multipliers[i].imag(), std::abs(f.multipliers[i]));
      mu.push_back({{"real", f.multipliers[i].real()},
                    {"imag", f.multipliers[i].imag()},
                    {"modulus", std::abs(f.multipliers[i])}});
    }
    std::printf("%s\n", f.stable ? "stable" : "UNSTABLE");
    std::filesystem::create_directories(out_dir);
    const std::string path = out_dir + "/analysis.json";
    std::ofstream(path) << nlohmann::json{{"period_s", f.period},
                                          {"floquet_multipliers", mu},
                                          {"stable", f.stable}}
                               .dump(2)
                        << "\n";
    std::fprintf(stderr, "sepdyn: wrote %s\n", path.c_str());
    return kOk;
  }
  const sepdyn::Equilibrium eq = sepdyn::find_equilibrium(s.scenario, t);
  const sepdyn::Linearization lin = sepdyn::linearize(s.scenario, eq, t);
  const sepdyn::Stability st = sepdyn::assess(lin.eigenvalues);
  const auto& model = s.scenario.system->model();
  std::printf("%s: equilibrium (residual %.1e)\n ", s.source.c_str(), eq.residual);
  for (int k = 0; k < model.num_coordinates(); ++k) {
    std::printf(" %s = %.6f", model.coordinates()[k].name.c_str(), eq.q[k]);
  }
  std::printf("\n");
  for (std::size_t c = 0; c < s.scenario.system->contacts().size(); ++c) {
    std::printf("  %s: shear = %.3f N  normal = %.3f N\n",
                s.scenario.system->contacts()[c].spec.name.c_str(), eq.contact_force[c][0],
                eq.contact_force[c][1]);
  }
  std::printf(
      "linearisation in %ld minimal coordinates; eigenvalues (1/s), damping ratio, natural "
      "frequency (rad/s):\n",
      static_cast<long>(lin.tangent.cols()));
  for (Eigen::Index i = 0; i < lin.eigenvalues.size(); ++i) {
    std::printf("  %12.5f %+12.5fi   zeta = %7.4f   wn = %9.4f\n", lin.eigenvalues[i].real(),
                lin.eigenvalues[i].imag(), st.damping_ratios[static_cast<std::size_t>(i)],
                st.natural_frequencies[static_cast<std::size_t>(i)]);
  }
  if (st.stable) {
    std::printf("stable; predicted 2 %% settling time %.3f s (ln(50) / slowest decay rate)\n",
                st.settling_time);
  } else {
    std::printf("UNSTABLE: largest real part %+.4f 1/s\n", st.largest_real_part);
  }
  std::filesystem::create_directories(out_dir);
  const std::string path = out_dir + "/analysis.json";
  std::ofstream(path) << sepdyn::analysis_json(s.scenario, eq, lin, st).dump(2) << "\n";
  std::fprintf(stderr, "sepdyn: wrote %s\n", path.c_str());
  if (lqr.design == "lqr") {
    std::vector<int> actuators;
    for (const auto& a : lqr.actuators) actuators.push_back(model.actuator_index(a, "--actuators"));
    if (actuators.empty()) {
      for (int a = 0; a < model.num_actuators(); ++a) actuators.push_back(a);
    }
    const sepdyn::DesignedFeedback d =
        sepdyn::design_lqr(s.scenario, eq, lin, lqr.q, lqr.r, actuators);
    const std::string designed = out_dir + "/designed.yaml";
    std::ofstream(designed) << sepdyn::scenario_with_linear_feedback(
        scenario_text(file), sets, model, d.kp, d.kd, d.reference);
    // the closed loop, from the designed file itself
    const sepdyn::ScenarioFile check = sepdyn::load_scenario(designed);
    const sepdyn::Stability cl = sepdyn::assess(
        sepdyn::linearize(check.scenario, sepdyn::find_equilibrium(check.scenario, t), t)
            .eigenvalues);
    std::printf("LQR (Q = %g I, R = %g I): closed loop %s, largest real part %+.4f 1/s; wrote %s\n",
                lqr.q, lqr.r, cl.stable ? "stable" : "UNSTABLE", cl.largest_real_part,
                designed.c_str());
  }
  return kOk;
}

int check(const std::string& file, const std::vector<std::string>& sets) {
  const sepdyn::ScenarioFile s = load(file, sets);
  const auto& model = s.scenario.system->model();
  std::printf("%s: valid\n  model %s: %d coordinates (", s.source.c_str(), model.name().c_str(),
              model.num_coordinates());
  for (int k = 0; k < model.num_coordinates(); ++k) {
    std::printf("%s%s", k ? ", " : "", model.coordinates()[k].name.c_str());
  }
  std::printf("), %d integrated\n",
              static_cast<int>(s.scenario.system->dynamic_coordinates().size()));
  std::printf("  contacts:");
  for (const auto& c : s.scenario.system->contacts())
    std::printf(" %s (%s)", c.spec.name.c_str(), to_string(c.spec.mode));
  std::printf("\n  controller: %s\n  simulation: %g s, %s, output every %g s\n",
              s.scenario.system->controller().describe().c_str(), s.scenario.simulation.end_time,
              to_string(s.scenario.simulation.integrator.kind),
              s.scenario.simulation.output_interval);
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sepdyn: dynamics of separable coupled rigid-body systems"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  sepdyn run                                   paper case 1 (built in) into out/\n"
      "  sepdyn run examples/paper/case3.yaml -o out/case3\n"
      "  sepdyn run examples/paper/case1.yaml --set controller.kp=600\n"
      "  sepdyn check examples/paper/case2.yaml\n"
      "  sepdyn compare examples/paper/case1.yaml -o out/reduction\n"
      "  sepdyn analyze examples/paper/case3.yaml\n"
      "  sepdyn analyze examples/paper/case3.yaml --design lqr --actuators u12,u13,u23\n"
      "  sepdyn list\n"
      "Exit codes: 0 ok, 2 invalid input, 3 simulation failed (recorded samples kept), 4 internal "
      "error");
  std::string file, out_dir = "out";
  std::vector<std::string> sets;
  bool quiet = false;
  auto* run_cmd =
      app.add_subcommand("run", "run a scenario; write timeseries.csv, summary.json, report.html");
  run_cmd->add_option("file", file, "scenario file (default: the built-in paper case 1)");
  run_cmd->add_option("-o,--output", out_dir, "output folder")->capture_default_str();
  run_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  run_cmd->add_flag("-q,--quiet", quiet, "print only the final values");
  auto* check_cmd = app.add_subcommand("check", "validate a scenario file without running it");
  check_cmd->add_option("file", file, "scenario file")->required();
  check_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  auto* compare_cmd = app.add_subcommand("compare",
                                         "validate the reduction: the base prescribed, then "
                                         "dynamic over a grid of inertias and servo gains");
  sepdyn::ReductionGrid grid;
  compare_cmd->add_option("file", file, "scenario file")->required();
  compare_cmd->add_option("-o,--output", out_dir, "output folder")->capture_default_str();
  compare_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  compare_cmd->add_option("--inertias", grid.inertias, "platform inertias (kg m^2 or kg)")
      ->delimiter(',');
  compare_cmd->add_option("--gains", grid.gains, "servo gains (N m/rad or N/m)")->delimiter(',');
  compare_cmd->add_flag("-q,--quiet", quiet, "print only the table");
  auto* analyze_cmd = app.add_subcommand(
      "analyze",
      "equilibrium, linearisation in the contact mode's minimal coordinates, eigenvalues");
  analyze_cmd->add_option("file", file, "scenario file (default: the built-in paper case 1)");
  analyze_cmd->add_option("-o,--output", out_dir, "output folder")->capture_default_str();
  analyze_cmd->add_option("--set", sets, "override a field: key.path=value (repeatable)");
  LqrOptions lqr;
  analyze_cmd->add_option("--design", lqr.design, "design a controller on the linearisation: lqr")
      ->check(CLI::IsMember({"lqr"}));
  analyze_cmd
      ->add_option("--q", lqr.q, "LQR state weight (Q = q I on the minimal coordinates and rates)")
      ->capture_default_str();
  analyze_cmd->add_option("--r", lqr.r, "LQR input weight (R = r I)")->capture_default_str();
  analyze_cmd->add_option("--actuators", lqr.actuators, "actuators the LQR may use (default: all)")
      ->delimiter(',');
  auto* list_cmd = app.add_subcommand("list", "list the built-in models and example scenarios");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*list_cmd) {
      std::printf(
          "built-in models:\n  paper-biped    the paper's three-link biped on a rotating "
          "platform\n");
      std::printf("example scenarios (built in; files under examples/):\n");
      for (const auto& s : sepdyn::builtin::scenarios())
        std::printf("  %-28s %s\n", s.path, s.description);
      return kOk;
    }
    if (*check_cmd) return check(file, sets);
    if (*compare_cmd) return compare(file, out_dir, sets, grid, quiet);
    if (*analyze_cmd) return analyze(file, out_dir, sets, lqr);
    return run(file, out_dir, sets, quiet);
  } catch (const sepdyn::InputError& e) {
    std::cerr << "sepdyn: error: " << e.what() << "\n";
    return kInputError;
  } catch (const std::exception& e) {
    std::cerr << "sepdyn: internal error: " << e.what() << "\n";
    return kInternalError;
  }
}
