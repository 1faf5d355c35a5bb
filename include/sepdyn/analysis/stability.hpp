#pragma once
/// \file
/// Stability figures of a linearisation's eigenvalues.

#include <vector>

#include <Eigen/Core>

namespace sepdyn {

struct Stability {
  bool stable = false;
  double largest_real_part = 0.0;  ///< 1/s
  /// predicted 2 % settling time of the slowest mode, ln(50) / min(-Re), s (inf if unstable)
  double settling_time = 0.0;
  std::vector<double> damping_ratios, natural_frequencies;  ///< per eigenvalue
};

Stability assess(const Eigen::VectorXcd& eigenvalues);

}  // namespace sepdyn
