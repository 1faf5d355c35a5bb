#pragma once
/// \file
/// Linear-quadratic regulators designed on a linearisation.

#include <vector>

#include "sepdyn/analysis/linearization.hpp"

namespace sepdyn {

/// Solves the continuous algebraic Riccati equation A'X + XA - XBR^-1B'X + Q = 0 for the
/// stabilising X (Q symmetric >= 0, R symmetric > 0) by Laub's Schur method on the Hamiltonian
/// [[A, -B R^-1 B'], [-Q, -A']] (SLICOT SB02MD, with scaling). Throws InputError if (A, B) cannot
/// be stabilised or (A, Q) is not detectable (the Hamiltonian has fewer than n stable
/// eigenvalues).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A,
                           const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// LQR gain K = R^-1 B' X for u = u* - K z, z = [xi, xid].
Eigen::MatrixXd lqr(const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R);

/// A feedback designed on a linearisation, to be *added* to the scenario's own controller (the
/// linearisation includes it): du = -Kp (q - reference) - Kd qd in the model's full coordinates
/// (a LinearFeedback with zero offset), from du = -K [xi, xid], xi = N'(q_d - q*_d),
/// xid = N' qd_d.
struct DesignedFeedback {
  Eigen::MatrixXd kp, kd;     ///< num_actuators x num_coordinates
  Eigen::VectorXd reference;  ///< q*
  Eigen::VectorXd offset;     ///< zero: the scenario's controller supplies u* at q*
};

/// LQR with weights Q = diag(q_weight) on [xi, xid] and R = r_weight I on the actuators in
/// `actuators` (indices; the others get no feedback).
DesignedFeedback design_lqr(const Scenario& scenario,
                            const Equilibrium& eq,
                            const Linearization& lin,
                            double q_weight,
                            double r_weight,
                            const std::vector<int>& actuators);

}  // namespace sepdyn
