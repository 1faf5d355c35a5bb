#pragma once
/// \file
/// A stability chart over two scenario fields (two gains, or a gain and a delay): at every
/// point of the grid, the equilibrium, its linearisation and its rightmost characteristic root
/// (delay_stability.hpp under delayed feedback). The stable cells are the chart's stability
/// region; for a delayed PD its boundary is the D-subdivision curve (docs/senses.md).

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "sepdyn/analysis/parameter_axis.hpp"
#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

struct ChartCell {
  double x = 0.0, y = 0.0;
  bool ok = false;                 ///< an equilibrium was found and linearised
  std::complex<double> rightmost;  ///< the rightmost root, 1/s
  std::string failure;
};

struct StabilityChart {
  ParameterAxis x, y;
  std::vector<ChartCell> cells;  ///< row by row: y outer, x inner
  int stable = 0, unstable = 0, failed = 0;
};

/// The scenario at one grid point (x value, y value).
using ScenarioAtPoint = std::function<Scenario(double x, double y)>;

/// Every point of the grid, on `threads` workers (0: every core); each point's equilibrium is
/// searched from the scenario's initial state.
StabilityChart stability_chart(const ScenarioAtPoint& scenario_at,
                               const ParameterAxis& x,
                               const ParameterAxis& y,
                               double time,
                               int threads = 0);

}  // namespace sepdyn
