#include "sepdyn/io/scenario_analysis.hpp"

#include <cstdio>

#include "sepdyn/analysis/minimal_chart.hpp"
#include "sepdyn/io/analysis_json.hpp"

namespace sepdyn {
namespace {

std::vector<std::string> default_outputs(const System& system) {
  std::vector<std::string> out;
  for (const auto& c : system.contacts()) {
    out.push_back(c.spec.name + ".shear");
    out.push_back(c.spec.name + ".normal");
  }
  if (!system.contacts().empty()) out.emplace_back("cop_x");
  return out;
}

nlohmann::json delay_json(const Linearization& lin, const DelayMargin& m) {
  nlohmann::json j;
  j["delays_s"] = lin.delays;
  j["A_present"] = matrix_json(lin.A_present);
  j["A_delayed"] = nlohmann::json::array();
  for (const auto& a : lin.A_delayed) j["A_delayed"].push_back(matrix_json(a));
  j["stable_without_delay"] = m.stable_without_delay;
  j["scanned_to_s"] = m.max_scanned_delay;
  j["delay_margin_s"] = m.found ? nlohmann::json(m.delay) : nlohmann::json();
  j["crossing_frequency_rad_s"] = m.found ? nlohmann::json(m.frequency) : nlohmann::json();
  if (m.found) j["delay_margin_scale"] = m.scale;
  return j;
}

bool is_frontal_skateboard(const ScenarioFile& file) {
  return file.resolved.contains("model") &&
         file.resolved["model"].value("builtin", "") == "skateboard-frontal";
}

}  // namespace

ScenarioAnalysis analyze_scenario(const ScenarioFile& file,
                                  const ScenarioAnalysisOptions& options) {
  ScenarioAnalysis out;
  const Scenario& s = file.scenario;
  if (file.disturbance_period > 0.0) {
    out.floquet = floquet(s, file.disturbance_period);
    out.json = floquet_json(*out.floquet);
    return out;
  }
  const double t = s.simulation.start_time;
  out.equilibrium = find_equilibrium(s, t);
  out.linearization =
      linearize(s, out.equilibrium, t,
                options.outputs.empty() ? default_outputs(*s.system) : options.outputs);
  const Linearization& lin = out.linearization;
  out.stability = assess(lin.eigenvalues);
  out.json = analysis_json(s, out.equilibrium, lin, out.stability);
  if (!lin.delays.empty()) {
    const DelayedSystem d = lin.delayed();
    const double longest = d.longest_delay();
    const double reach = options.delay_max > 0.0 ? options.delay_max : 5.0 * longest;
    out.delay_margin = delay_margin(d, reach / longest);
    out.json["delay"] = delay_json(lin, *out.delay_margin);
  }
  if (options.with_sets && is_frontal_skateboard(file)) {
    const ParameterAxis axis = parse_parameter_axis(
        "critical speed",
        "model.parameters.speed=0:" + std::to_string(kCriticalSpeedSearchMax) + ":201");
    const auto scenario_at = [&](double value) {
      char text[64];
      std::snprintf(text, sizeof text, "model.parameters.speed=%.17g", value);
      return options.with_sets({text});
    };
    out.along_speed = stability_along(scenario_at, axis, t);
    nlohmann::json j;
    j["searched_m_s"] = {0.0, kCriticalSpeedSearchMax};
    j["critical_speed_m_s"] = nullptr;
    for (const StabilityCrossing& c : out.along_speed->crossings) {
      if (!c.stabilising) continue;
      out.critical_speed = c;
      j["critical_speed_m_s"] = c.value;
      j["kind"] = c.kind;
      break;
    }
    out.json["critical_speed_m_s"] = j["critical_speed_m_s"];
    out.json["critical_speed"] = j;
  }
  // a quadratic form of z(t) alone proves nothing about a delayed loop
  if (out.stability.stable && lin.delays.empty()) {
    const MinimalChart chart(s, out.equilibrium.q, t, out.equilibrium.controller_states);
    out.lyapunov = estimate_domain_of_attraction(chart, lin.A);
    out.json["lyapunov"] = lyapunov_json(*out.lyapunov);
  }
  return out;
}

}  // namespace sepdyn
