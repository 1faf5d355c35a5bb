#pragma once
/// \file
/// Stability along a parameter: the equilibrium, its linearisation and eigenvalues at each value
/// of one scenario field (any `--set` path), and every crossing of the imaginary axis located
/// by bisection on the leading real part: a divergence (a real eigenvalue through zero) or a
/// flutter (a complex pair, with its frequency).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sepdyn/analysis/parameter_axis.hpp"
#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

/// Where the leading real part changes sign between two values.
struct StabilityCrossing {
  double value = 0.0;        ///< the parameter, to `relative_tolerance`
  std::string kind;          ///< "divergence" (a real eigenvalue) or "flutter" (a complex pair)
  double frequency = 0.0;    ///< rad/s: the pair's imaginary part at the crossing (0: divergence)
  bool stabilising = false;  ///< the leading real part goes from > 0 to < 0 as the value grows
};

struct StabilityAlong {
  ParameterAxis axis;
  std::vector<double> values;
  std::vector<Eigen::VectorXcd> eigenvalues;  ///< per value (empty: no equilibrium there)
  std::vector<double> leading_real_part;      ///< per value, 1/s (NaN: no equilibrium)
  std::vector<std::string> failures;          ///< per value: why there is none ("" if there is)
  std::vector<StabilityCrossing> crossings;
};

/// The scenario at one value of the axis' field (the command reloads its file with one more
/// `--set`).
using ScenarioAt = std::function<Scenario(double value)>;

/// The equilibrium at `time` at each value of `axis`: the first searched from the scenario's
/// initial state, each next one from the previous value's (continuation, so the branch the
/// first value found is followed). A value without an equilibrium is recorded, not fatal. Crossings
/// are refined until the bracket is below `relative_tolerance` of the value (absolute near zero).
StabilityAlong stability_along(const ScenarioAt& scenario_at,
                               const ParameterAxis& axis,
                               double time,
                               double relative_tolerance = 1e-7);

}  // namespace sepdyn
