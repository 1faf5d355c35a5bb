#pragma once
/// \file
/// Validating the reduction (paper Eq. 9-11): the scenario run with its base prescribed, and
/// again with every base coordinate dynamic (Eq. 14: inertia I and a servo of gain G tracking
/// the same profile) over a grid of I and G. The errors of the dynamic runs against the
/// prescribed one show when the dominant subsystem may be replaced by its kinematics.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {

/// The grid. Each servo is nu_2 = G (e + kd de/dt) with kd = 2 sqrt(I / G): critically damped,
/// bandwidth sqrt(G / I).
struct ReductionGrid {
  std::vector<double> inertias{1e1, 1e2, 1e3, 1e4};  ///< kg m^2 (or kg)
  std::vector<double> gains{1e4, 1e6, 1e8, 1e10};    ///< N m/rad (or N/m)
};

/// One dynamic run against the prescribed one.
struct ReductionRow {
  double inertia = 0.0, gain = 0.0;
  bool completed = false;
  std::string error;
  std::vector<std::pair<std::string, double>> errors;  ///< (column, max |dynamic - prescribed|)
  double max_angle_error = 0.0;                        ///< rad, over every body angle
  double max_force_error = 0.0;                        ///< N, over every support force
  double tracking_error = 0.0;                         ///< largest |base coordinate - its profile|
  double wall_time = 0.0;                              ///< s
  long rhs_evaluations = 0;
};

struct ReductionStudy {
  std::string source;
  double prescribed_wall_time = 0.0;
  long prescribed_rhs_evaluations = 0;
  std::vector<std::string> base_coordinates;  ///< the ones made dynamic
  std::vector<ReductionRow> rows;
};

/// Runs the study for a scenario file (with --set style overrides). Throws InputError if the
/// scenario has no prescribed base coordinate.
ReductionStudy compare_reduction(const std::string& path,
                                 const std::vector<std::string>& overrides,
                                 const ReductionGrid& grid,
                                 const ProgressFn& progress = {});

/// The study as CSV (one row per inertia and gain; columns name the quantity and its unit).
void write_reduction_csv(const ReductionStudy& study, const std::string& path);
/// The study as JSON.
nlohmann::json reduction_json(const ReductionStudy& study);

}  // namespace sepdyn
