#pragma once
/// \file
/// What `sepdyn analyze` and Python's `sepdyn.analyze` compute for a scenario, in one place so
/// that the two agree: the Floquet multipliers under a periodic disturbance; otherwise the
/// equilibrium, its linearisation and stability, the delay margin of delayed feedback, a
/// frontal skateboard's critical speed, and the Lyapunov estimate of the domain of attraction
/// when stable and undelayed. The command's options (--along, --chart, --basin, --design) build
/// on it.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/analysis/delay_stability.hpp"
#include "sepdyn/analysis/floquet.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/lyapunov.hpp"
#include "sepdyn/analysis/stability.hpp"
#include "sepdyn/analysis/stability_along.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

struct ScenarioAnalysisOptions {
  /// The linearisation's outputs (empty: every contact's shear and normal force, and cop_x).
  std::vector<std::string> outputs;
  /// How far the delay margin's scan reaches, s (0: five times the longest delay).
  double delay_max = 0.0;
  /// The scenario with further `--set` values: the critical speed of a frontal skateboard
  /// (builtin skateboard-frontal) is searched along model.parameters.speed with it. Unset: not
  /// searched.
  std::function<Scenario(const std::vector<std::string>& sets)> with_sets;
};

/// The fastest a critical speed is searched up to, m/s: beyond any board's.
constexpr double kCriticalSpeedSearchMax = 20.0;

struct ScenarioAnalysis {
  /// A periodic disturbance's multipliers (its response has no equilibrium): nothing else set.
  std::optional<Floquet> floquet;
  Equilibrium equilibrium;
  Linearization linearization;
  Stability stability;
  std::optional<DelayMargin> delay_margin;  ///< delayed feedback
  /// A frontal skateboard's equilibrium along its speed, and the first crossing that makes the
  /// straight run stable (none: not within the search).
  std::optional<StabilityAlong> along_speed;
  std::optional<StabilityCrossing> critical_speed;
  std::optional<LyapunovEstimate> lyapunov;  ///< stable and undelayed
  nlohmann::json json;                       ///< analysis.json
};

/// Throws SimulationError when there is nothing to analyse (no equilibrium near the initial
/// state, a contact mode that holds every coordinate), InputError for an unknown output.
ScenarioAnalysis analyze_scenario(const ScenarioFile& file,
                                  const ScenarioAnalysisOptions& options = {});

}  // namespace sepdyn
