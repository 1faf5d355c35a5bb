#pragma once
/// \file
/// Stability figures of a linearisation's eigenvalues.

#include <vector>

#include <Eigen/Core>

namespace sepdyn {

/// An eigenvalue whose real part is within 1e-9 (max(1, |lambda|_max)) of zero is neutral: on the
/// imaginary axis to rounding (a free platform's spin angle, an undamped mode).
struct Stability {
  bool stable = false;    ///< asymptotically: every real part negative, none neutral
  bool unstable = false;  ///< some real part positive, beyond the neutral band
  int neutral = 0;  ///< eigenvalues on the imaginary axis; stable = unstable = false: marginal
  double largest_real_part = 0.0;  ///< 1/s
  /// predicted 2 % settling time of the slowest mode, ln(50) / min(-Re), s (inf if unstable)
  double settling_time = 0.0;
  std::vector<double> damping_ratios, natural_frequencies;  ///< per eigenvalue
};

Stability assess(const Eigen::VectorXcd& eigenvalues);

/// "stable", "marginal" or "unstable".
const char* verdict(const Stability& stability);

}  // namespace sepdyn
