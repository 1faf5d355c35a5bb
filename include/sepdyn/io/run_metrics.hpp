#pragma once
/// \file
/// A finished run's loading figures, read off its trajectory: what summary.json reports per
/// contact and for the energy account, and what a sweep's row keeps without building the whole
/// summary.

#include <string>
#include <vector>

#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// A contact's loading over the run.
struct ContactLoading {
  double min_normal = 0.0;  ///< N, the least normal force (0: it separates)
  /// The largest |shear| / normal while stuck with a load (sliding, the ratio is mu_k by law);
  /// meaningful only when `stuck`.
  double friction_needed = 0.0;
  bool stuck = false;  ///< ever stuck with a load
};

/// From the columns `<contact>.shear`, `.normal` and `.mode`.
ContactLoading contact_loading(const Trajectory& trajectory, const std::string& contact);

/// The largest |energy_residual| over the run (J): the work-energy balance's worst error.
double largest_energy_residual(const Trajectory& trajectory);

/// The value of largest magnitude, with its sign (0 for none): a drive's peak load.
double peak_value(const std::vector<double>& series);

/// The largest |x(t) - x(0)| (0 for none): how far an angle went from where it started.
double largest_excursion(const std::vector<double>& series);

}  // namespace sepdyn
