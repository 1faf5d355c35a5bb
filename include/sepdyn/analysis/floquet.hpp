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
  bool stable = false;
};

Floquet floquet(const Scenario& scenario, double period, int settle_periods = 10);

}  // namespace sepdyn
