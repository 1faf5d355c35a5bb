#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>

#include "command_support.hpp"
#include "commands.hpp"

#include "sepdyn/analysis/delay_stability.hpp"
#include "sepdyn/analysis/lqr.hpp"
#include "sepdyn/analysis/stability_along.hpp"
#include "sepdyn/analysis/stability_chart.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/io/analysis_json.hpp"
#include "sepdyn/io/run_outputs.hpp"
#include "sepdyn/io/scenario_analysis.hpp"

namespace cli {
namespace {

void print_equilibrium(const sepdyn::ScenarioFile& s, const sepdyn::Equilibrium& eq) {
  const auto& model = s.scenario.system->model();
  std::printf("%s: equilibrium (residual %.1e)\n ", s.source.c_str(), eq.residual);
  for (int k = 0; k < model.num_coordinates(); ++k) {
    const sepdyn::Coordinate& c = model.coordinates()[k];
    std::printf(" %s = %.6f %s", c.name.c_str(), eq.q[k], c.is_angle ? "rad" : "m");
  }
  std::printf("\n");
  const auto& contacts = s.scenario.system->contacts();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    std::printf("  %s: shear = %.3f N  normal = %.3f N\n", contacts[c].spec.name.c_str(),
                eq.contact_force[c][0], eq.contact_force[c][1]);
  }
  if (!contacts.empty() && std::isfinite(eq.centre_of_pressure))
    std::printf("  centre of pressure: %.4f m\n", eq.centre_of_pressure);
  const auto columns = s.scenario.system->controller().state_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::printf("  %s = %.6g %s (a controller state)\n", columns[i].first.c_str(),
                eq.controller_states[static_cast<Eigen::Index>(i)], columns[i].second.c_str());
  }
}

void print_stability(const sepdyn::Linearization& lin, const sepdyn::Stability& st) {
  const long filters = static_cast<long>(lin.A.rows() - 2 * lin.tangent.cols());
  std::printf(
      "linearisation in %ld minimal coordinates%s; eigenvalues (1/s), damping ratio, "
      "natural frequency (rad/s):\n",
      static_cast<long>(lin.tangent.cols()),
      filters > 0
          ? (" and " + std::to_string(filters) + " controller state" + (filters > 1 ? "s" : ""))
                .c_str()
          : "");
  for (Eigen::Index i = 0; i < lin.eigenvalues.size(); ++i) {
    const double wn = st.natural_frequencies[static_cast<std::size_t>(i)];
    std::printf("  lambda = %12.5f %+12.5fi 1/s", lin.eigenvalues[i].real(),
                lin.eigenvalues[i].imag());
    // a zero eigenvalue (a free coordinate) has no damping ratio: -zeta = re / |lambda| is 0/0
    if (wn > 1e-9) {
      std::printf("   zeta = %7.4f   wn = %9.4f rad/s\n",
                  st.damping_ratios[static_cast<std::size_t>(i)], wn);
    } else {
      std::printf("   zeta =       -   wn =    0      (a zero eigenvalue)\n");
    }
  }
  if (st.stable) {
    std::printf(
        "stable (margin %.4f 1/s); predicted 2 %% settling time %.3f s (ln(50) / slowest decay "
        "rate)\n",
        -st.largest_real_part, st.settling_time);
  } else if (st.unstable) {
    std::printf("UNSTABLE: largest real part %+.4f 1/s\n", st.largest_real_part);
  } else {
    std::printf(
        "MARGINAL: %d eigenvalue(s) on the imaginary axis (a free coordinate such as an "
        "undriven platform's angle, or an undamped mode), none to the right of it\n",
        st.neutral);
  }
}

// the basin cells the Lyapunov estimate covers, and how many of them recovered
std::pair<int, int> estimate_inside_basin(const sepdyn::BasinMap& map,
                                          const sepdyn::LyapunovEstimate& e) {
  int inside = 0, recovered = 0;
  for (const auto& c : map.cells) {
    if (!(c.level <= e.level)) continue;
    ++inside;
    recovered += c.outcome == sepdyn::BasinOutcome::Recovered;
  }
  return {inside, recovered};
}

// writes analysis.json, then the scenario's own response with the analysis drawn in its report
int write_analysis(const sepdyn::ScenarioFile& s,
                   const std::string& out_dir,
                   const nlohmann::json& json,
                   bool quiet) {
  sepdyn::ensure_output_folder(out_dir);
  const std::string path = out_dir + "/analysis.json";
  std::ofstream(path) << json.dump(2) << "\n";
  const sepdyn::SimulationResult response = sepdyn::run(s.scenario);
  const auto written = sepdyn::write_outputs(s, response, out_dir, {{"analysis", json}});
  if (!quiet) {
    std::fprintf(stderr, "sepdyn: wrote %s", path.c_str());
    for (const auto& w : written) std::fprintf(stderr, " %s", w.c_str());
    std::fprintf(stderr, "\n");
  }
  if (!response.completed) {
    std::fprintf(stderr,
                 "sepdyn: note: the scenario's own run stopped early (%s); its samples are kept\n",
                 response.error.c_str());
  }
  return kOk;
}

void print_floquet(const sepdyn::ScenarioFile& s, const sepdyn::Floquet& f) {
  std::printf(
      "%s: periodic disturbance (period %.4f s); Floquet multipliers of the periodic response\n"
      "in %ld minimal coordinates (|mu| < 1: stable):\n",
      s.source.c_str(), f.period, static_cast<long>(f.tangent.cols()));
  for (Eigen::Index i = 0; i < f.multipliers.size(); ++i) {
    std::printf("  %12.6f %+12.6fi   |mu| = %.6f\n", f.multipliers[i].real(),
                f.multipliers[i].imag(), std::abs(f.multipliers[i]));
  }
  if (f.stable) {
    std::printf("stable\n");
  } else if (f.unstable) {
    std::printf("UNSTABLE\n");
  } else {
    std::printf(
        "MARGINAL: %d multiplier(s) within %g of the unit circle (a free coordinate such as a "
        "board free to roll), none outside it\n",
        f.neutral, sepdyn::kFloquetNeutralBand);
  }
}

void design(const std::string& file,
            const std::vector<std::string>& sets,
            const sepdyn::ScenarioFile& s,
            const sepdyn::Equilibrium& eq,
            const sepdyn::Linearization& lin,
            const std::string& out_dir,
            const AnalyzeOptions& options) {
  const auto& model = s.scenario.system->model();
  const double t = s.scenario.simulation.start_time;
  std::vector<int> actuators;
  for (const auto& a : options.actuators)
    actuators.push_back(model.actuator_index(a, "--actuators"));
  if (actuators.empty()) {
    for (int a = 0; a < model.num_actuators(); ++a) actuators.push_back(a);
  }
  const sepdyn::DesignedFeedback d =
      sepdyn::design_lqr(s.scenario, eq, lin, options.q, options.r, actuators);
  // the closed loop: the scenario's spec with the feedback added
  const sepdyn::ScenarioFile closed = sepdyn::build_scenario(
      sepdyn::with_linear_feedback(load_spec(file, sets), model, d.kp, d.kd, d.reference));
  const sepdyn::Stability cl = sepdyn::assess(
      sepdyn::linearize(closed.scenario, sepdyn::find_equilibrium(closed.scenario, t), t)
          .eigenvalues);
  // the same feedback as a scenario file, which must load as it was designed
  const std::string designed = out_dir + "/designed.yaml";
  std::ofstream(designed) << sepdyn::scenario_with_linear_feedback(scenario_text(file), sets, model,
                                                                   d.kp, d.kd, d.reference);
  sepdyn::load_scenario(designed);
  std::printf("LQR (Q = %g I, R = %g I): closed loop %s, largest real part %+.4f 1/s; wrote %s\n",
              options.q, options.r, cl.stable ? "stable" : "UNSTABLE", cl.largest_real_part,
              designed.c_str());
}

// --along: the equilibrium's eigenvalues at each value of one field, and the crossings
int analyze_along(const std::string& file,
                  const std::vector<std::string>& sets,
                  const sepdyn::ScenarioFile& s,
                  const std::string& out_dir,
                  const AnalyzeOptions& options) {
  const sepdyn::ParameterAxis axis = sepdyn::parse_parameter_axis("--along", options.along);
  const auto scenario_at = [&](double value) {
    std::vector<std::string> with = sets;
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    with.push_back(axis.path + "=" + text);
    return load(file, with).scenario;
  };
  scenario_at(axis.from);  // a path that does not exist is an input error before the work
  const sepdyn::StabilityAlong along =
      sepdyn::stability_along(scenario_at, axis, s.scenario.simulation.start_time);
  std::printf("stability along %s (%d values):\n  %14s %16s  %s\n", axis.path.c_str(), axis.count,
              "value", "leading Re 1/s", "verdict");
  for (std::size_t i = 0; i < along.values.size(); ++i) {
    const double re = along.leading_real_part[i];
    std::printf("  %14.6g %16.6g  %s\n", along.values[i], re,
                std::isnan(re) ? ("no equilibrium: " + along.failures[i].substr(0, 60)).c_str()
                : re < 0.0     ? "stable"
                : std::abs(re) <= 1e-9 ? "marginal (on the axis)"
                                       : "not stable");
  }
  if (along.crossings.empty()) std::printf("no crossing of the imaginary axis in the range\n");
  for (const sepdyn::StabilityCrossing& c : along.crossings) {
    std::printf("crossing: %s = %.9g  %s (%s)", axis.path.c_str(), c.value, c.kind.c_str(),
                c.stabilising ? "stabilising as it grows" : "destabilising as it grows");
    if (c.kind == "flutter") std::printf("  frequency %.6g rad/s", c.frequency);
    std::printf("\n");
  }
  return write_analysis(s, out_dir, {{"along", sepdyn::stability_along_json(along)}},
                        options.quiet);
}

// a skateboard: the critical speed above which the straight run is self-stable, the first
// stabilising crossing along the speed from standing still (docs/skateboard.md)
void print_critical_speed(const sepdyn::ScenarioAnalysis& a) {
  if (a.critical_speed) {
    std::printf("critical speed: %.9g m/s (%s); the straight run is self-stable above it\n",
                a.critical_speed->value, a.critical_speed->kind.c_str());
  } else {
    std::printf("critical speed: none in 0 to %g m/s (the straight run is %s throughout)\n",
                sepdyn::kCriticalSpeedSearchMax,
                a.along_speed->leading_real_part.front() > 1e-9 ? "unstable" : "stable");
  }
}

// --chart's two axes, x then y
std::pair<sepdyn::ParameterAxis, sepdyn::ParameterAxis> chart_axes(const AnalyzeOptions& options) {
  if (options.chart.size() != 2) {
    throw sepdyn::InputError("--chart: given " + std::to_string(options.chart.size()) +
                             " times; give it twice, PATH=FROM:TO:COUNT for x and then for y");
  }
  const sepdyn::ParameterAxis x = sepdyn::parse_parameter_axis("--chart", options.chart[0]);
  const sepdyn::ParameterAxis y = sepdyn::parse_parameter_axis("--chart", options.chart[1]);
  // one field on both axes would chart the y value alone, drawn as if over two
  sepdyn::check_input(x.path != y.path, "--chart", y.path,
                      "is the x axis's field too; give two different fields");
  return {x, y};
}

// --chart: the rightmost root over a grid of two fields
int analyze_chart(const std::string& file,
                  const std::vector<std::string>& sets,
                  const sepdyn::ScenarioFile& s,
                  const std::string& out_dir,
                  const AnalyzeOptions& options) {
  // (named, not bound: clang 14 cannot capture a structured binding in the lambda below)
  const auto axes = chart_axes(options);
  const sepdyn::ParameterAxis &x = axes.first, &y = axes.second;
  const auto scenario_at = [&](double vx, double vy) {
    std::vector<std::string> with = sets;
    for (const auto& [path, v] : {std::pair{&x.path, vx}, std::pair{&y.path, vy}}) {
      char number[32];
      std::snprintf(number, sizeof number, "%.17g", v);
      with.push_back(*path + "=" + number);
    }
    return load(file, with).scenario;
  };
  scenario_at(x.from, y.from);  // a path that does not exist is an input error before the work
  const sepdyn::StabilityChart chart =
      sepdyn::stability_chart(scenario_at, x, y, s.scenario.simulation.start_time, options.threads);
  std::printf(
      "stability chart over %s x %s (%d x %d): %d stable, %d unstable, %d without an "
      "equilibrium\n",
      x.path.c_str(), y.path.c_str(), x.count, y.count, chart.stable, chart.unstable, chart.failed);
  return write_analysis(s, out_dir, {{"chart", sepdyn::stability_chart_json(chart)}},
                        options.quiet);
}

// delayed feedback: the delay margin
void print_delay_margin(const sepdyn::Linearization& lin, const sepdyn::DelayMargin& m) {
  if (m.found) {
    std::printf(
        "delayed feedback (delays %s s): delay margin %.6g s (the delays x %.6g), crossing at "
        "%.6g rad/s\n",
        nlohmann::json(lin.delays).dump().c_str(), m.delay, m.scale, m.frequency);
  } else if (!m.stable_without_delay) {
    std::printf("delayed feedback: unstable even without the delays: no delay margin\n");
  } else {
    std::printf("delayed feedback: stable for every delay up to %.6g s (--delay-max)\n",
                m.max_scanned_delay);
  }
}

}  // namespace

int analyze(const std::string& file,
            const OutputFolder& output,
            const std::vector<std::string>& sets,
            const AnalyzeOptions& options) {
  const sepdyn::ScenarioFile s = load(file, sets);
  // the axes refused before there is a folder; a --set of an axis's field would be replaced at
  // every point
  std::vector<std::pair<std::string, const char*>> swept;
  if (!options.along.empty())
    swept.emplace_back(sepdyn::parse_parameter_axis("--along", options.along).path, "--along");
  if (!options.chart.empty()) {
    const auto [x, y] = chart_axes(options);
    swept.emplace_back(x.path, "--chart");
    swept.emplace_back(y.path, "--chart");
  }
  for (const std::string& set : sets) {
    for (const auto& [path, option] : swept) {
      sepdyn::check_input(set.substr(0, set.find('=')) != path, "--set", set,
                          path + " is the " + option + " field, which sets it at every point; " +
                              "leave out the --set");
    }
  }
  const std::string out_dir = results_folder(output, s, "-analyze");  // before the work
  if (!options.along.empty()) return analyze_along(file, sets, s, out_dir, options);
  if (!options.chart.empty()) return analyze_chart(file, sets, s, out_dir, options);
  const double t = s.scenario.simulation.start_time;
  const sepdyn::System& system = *s.scenario.system;
  sepdyn::ScenarioAnalysisOptions ao;
  ao.outputs = options.outputs;
  ao.delay_max = options.delay_max;
  ao.with_sets = [&](const std::vector<std::string>& more) {
    std::vector<std::string> with = sets;
    with.insert(with.end(), more.begin(), more.end());
    return load(file, with).scenario;
  };
  const sepdyn::ScenarioAnalysis a = sepdyn::analyze_scenario(s, ao);
  if (a.floquet) {
    print_floquet(s, *a.floquet);
    return write_analysis(s, out_dir, a.json, options.quiet);
  }
  const sepdyn::Equilibrium& eq = a.equilibrium;
  const sepdyn::Linearization& lin = a.linearization;
  const sepdyn::Stability& st = a.stability;
  print_equilibrium(s, eq);
  print_stability(lin, st);
  nlohmann::json json = a.json;
  if (a.delay_margin) print_delay_margin(lin, *a.delay_margin);
  if (a.along_speed) print_critical_speed(a);
  const std::optional<sepdyn::LyapunovEstimate>& lyapunov = a.lyapunov;
  if (lyapunov) {
    std::printf(
        "Lyapunov estimate of the domain of attraction: z'Pz <= %.4g (A'P + PA = -I), bounded "
        "by %s;\n  checked on %d rays and %d samples (%d shrank it); reach along each minimal "
        "coordinate and rate:",
        lyapunov->level, lyapunov->limited_by.c_str(), lyapunov->rays, lyapunov->samples,
        lyapunov->sample_violations);
    for (Eigen::Index i = 0; i < lyapunov->extent.size(); ++i)
      std::printf(" %.4g", lyapunov->extent[i]);
    std::printf("\n");
  }
  const sepdyn::MinimalChart chart(s.scenario, eq.q, t, eq.controller_states);
  if (options.basin && chart.num_controller_states() > 0) {
    // its starts would vary the body's state alone, leaving the filters settled on it
    std::printf(
        "basin map: skipped (the controller has states of its own, which its starts "
        "do not vary)\n");
  } else if (options.basin && chart.size() > 0) {
    auto axes = sepdyn::default_basin_axes(chart, lyapunov ? &*lyapunov : nullptr);
    if (!options.basin_x.empty())
      axes[0] = sepdyn::parse_basin_axis(system, "--basin-x", options.basin_x);
    if (!options.basin_y.empty())
      axes[1] = sepdyn::parse_basin_axis(system, "--basin-y", options.basin_y);
    sepdyn::BasinOptions bo;
    bo.horizon = options.basin_horizon;
    bo.threads = options.threads;
    const bool show = !options.quiet && isatty(2);
    const sepdyn::BasinMap map = sepdyn::basin_map(
        s.scenario, chart, axes[0], axes[1], lyapunov ? &*lyapunov : nullptr, st.settling_time, bo,
        [&](double done, double total) {
          if (show) std::fprintf(stderr, "\rsepdyn: basin start %.0f / %.0f", done, total);
          if (show && done == total) std::fprintf(stderr, "\n");
        });
    const auto trace = lyapunov ? sepdyn::level_set_trace(chart, *lyapunov, axes[0], axes[1])
                                : std::vector<std::array<double, 2>>{};
    json["basin"] = sepdyn::basin_json(map, trace);
    std::printf("basin map over %s [%g, %g] %s x %s [%g, %g] %s, %g s per start (%.2f s wall):",
                map.x.label.c_str(), map.x.min, map.x.max, map.x.unit.c_str(), map.y.label.c_str(),
                map.y.min, map.y.max, map.y.unit.c_str(), map.horizon, map.wall_time);
    for (const auto& [outcome, n] : json["basin"]["counts"].items())
      std::printf(" %d %s", n.get<int>(), outcome.c_str());
    std::printf("\n");
    if (lyapunov) {
      const auto [inside, recovered] = estimate_inside_basin(map, *lyapunov);
      std::printf("  of the %d starts inside the Lyapunov estimate, %d recovered\n", inside,
                  recovered);
      json["basin"]["lyapunov_cells"] = {{"inside", inside}, {"recovered", recovered}};
    }
  }
  if (options.design == "lqr") {
    design(file, sets, s, eq, lin, out_dir, options);
  }
  return write_analysis(s, out_dir, json, options.quiet);
}

}  // namespace cli
