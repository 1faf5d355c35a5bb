#pragma once
/// \file
/// Consistent initial states: the contacts active at the start must hold (gap and gap rate zero).

#include <string>

#include "sepdyn/sim/system.hpp"

namespace sepdyn {

/// Largest violation of the active contacts at (q, qd): position (m) and velocity (m/s), with a
/// readable account per contact.
struct ConstraintResidual {
  double position = 0.0;
  double velocity = 0.0;
  std::string detail;  ///< e.g. "foot2: gap [0.01, -0.002] m, rate [0, 0] m/s"
};

/// Gaps, gap rates and Jacobian (over every coordinate) of the rows the initial contact modes
/// hold at (q, qd): both rows of a stuck contact, the normal row of a sliding one.
void active_constraint_rows(const System& system,
                            const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd,
                            Eigen::VectorXd& gap,
                            Eigen::VectorXd& rate,
                            Eigen::MatrixXd& J);

/// Residual of the active contacts at (q, qd); q and qd are full coordinate vectors.
ConstraintResidual constraint_residual(const System& system,
                                       const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd);

/// Moves the dynamic coordinates of (q, qd) onto the active constraints by Gauss-Newton with the
/// least change (minimum norm) of q and then of qd. Throws InputError if it does not converge.
void project_onto_constraints(const System& system, Eigen::VectorXd& q, Eigen::VectorXd& qd);

/// Sets every base coordinate of (q, qd) from its profile at time t (a dynamic base coordinate
/// starts on its servo's target).
void apply_base_profiles(const Model& model, double t, Eigen::VectorXd& q, Eigen::VectorXd& qd);

/// Sets only the prescribed base coordinates of (q, qd) from their profiles at time t: a
/// dynamic base coordinate is part of the state and keeps its value.
void apply_prescribed_profiles(const Model& model,
                               double t,
                               Eigen::VectorXd& q,
                               Eigen::VectorXd& qd);

}  // namespace sepdyn
