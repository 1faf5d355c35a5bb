#pragma once
/// \file
/// Floquet multipliers of the periodic response to a periodic disturbance.

#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

/// Floquet analysis of a periodic disturbance (period T): the monodromy matrix of the periodic
/// response in the minimal coordinates, by central differences of one-period flows of the full
/// nonlinear simulation, started on the periodic orbit (reached by simulating `settle_periods`
/// periods first).
struct Floquet {
  double period = 0.0;
  Eigen::MatrixXd tangent;       ///< N at the orbit's point
  Eigen::MatrixXd monodromy;     ///< 2k x 2k
  Eigen::VectorXcd multipliers;  ///< its eigenvalues; |mu| < 1 for every one: stable
  /// Multipliers within kFloquetNeutralBand of the unit circle: a direction one period neither
  /// grows nor shrinks (a board free to roll), to the monodromy's accuracy.
  int neutral = 0;
  bool stable = false;    ///< every |mu| below 1 less the band
  bool unstable = false;  ///< some |mu| above 1 plus the band; neither: marginal
};

/// The monodromy's differences of perturbed one-period flows match exp(lambda T) to 1e-4
/// (tests/analysis/linearization_test.cpp): a multiplier nearer the unit circle than ten times
/// that is neutral.
constexpr double kFloquetNeutralBand = 1e-3;

/// "stable", "unstable" or "marginal".
const char* verdict(const Floquet& f);

Floquet floquet(const Scenario& scenario, double period, int settle_periods = 10);

}  // namespace sepdyn
