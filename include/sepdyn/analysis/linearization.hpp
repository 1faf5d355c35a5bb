#pragma once
/// \file
/// Equilibria and linearisation of a scenario in the minimal coordinates of its contact mode.
///
/// With the contacts active, the configuration lies on the constraint manifold C(q) = 0. Its
/// tangent space at q* is spanned by the columns of N (an orthonormal basis of the null space of
/// the constraint Jacobian), and a nearby state is q = P(q* + N xi), qd = N xid, with P the
/// projection back onto the manifold. The linearisation is
/// \f[ \dot{[\xi, \dot\xi]} = A [\xi, \dot\xi],\quad
///     A = \begin{bmatrix} 0 & I \\ \partial\ddot\xi/\partial\xi & \partial\ddot\xi/\partial\dot\xi
///     \end{bmatrix},\quad \ddot\xi = N^T \ddot q \f]
/// by central differences of sepdyn's own constrained dynamics. The disturbance must be steady
/// (a constant spin rate, a still base): the equilibrium is a state at rest in the base frame.

#include <complex>
#include <vector>

#include <nlohmann/json.hpp>

#include "sepdyn/sim/scenario.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {

/// A static equilibrium of the scenario's contact mode.
struct Equilibrium {
  Eigen::VectorXd q;                   ///< every coordinate
  std::vector<Vector2> contact_force;  ///< [shear, normal] per contact, N
  Eigen::VectorXd u;                   ///< actuator inputs there, N m
  double residual = 0.0;               ///< largest |qdd| left, 1/s^2
  int iterations = 0;
};

/// Newton on qdd = 0 over the minimal coordinates, from the scenario's initial state, at
/// `time`. Throws SimulationError if it does not converge.
Equilibrium find_equilibrium(const Scenario& scenario, double time);

/// A linearisation about an equilibrium.
struct Linearization {
  Eigen::MatrixXd tangent;  ///< N: nd x k, the minimal coordinates' directions in q_d
  Eigen::MatrixXd A;        ///< 2k x 2k
  Eigen::MatrixXd B;        ///< 2k x num_actuators: d [xid, xidd] / d u
  Eigen::VectorXcd eigenvalues;
};

Linearization linearize(const Scenario& scenario, const Equilibrium& eq, double time);

/// Stability figures of an eigenvalue set.
struct Stability {
  bool stable = false;
  double largest_real_part = 0.0;  ///< 1/s
  /// predicted 2 % settling time of the slowest mode, ln(50) / min(-Re), s (inf if unstable)
  double settling_time = 0.0;
  std::vector<double> damping_ratios, natural_frequencies;  ///< per eigenvalue
};

Stability assess(const Eigen::VectorXcd& eigenvalues);

/// All of it as JSON (for `sepdyn analyze`).
nlohmann::json analysis_json(const Scenario& scenario,
                             const Equilibrium& eq,
                             const Linearization& lin,
                             const Stability& st);

}  // namespace sepdyn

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

namespace sepdyn {

/// Solves the continuous algebraic Riccati equation A'X + XA - XBR^-1B'X + Q = 0 for the
/// stabilising X (Q symmetric >= 0, R symmetric > 0), from the stable invariant subspace of the
/// Hamiltonian [[A, -B R^-1 B'], [-Q, -A']] (complex eigenvectors, X = Re(V2 V1^-1)). Throws
/// InputError if (A, B) cannot be stabilised (an eigenvalue on the imaginary axis).
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A,
                           const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// LQR gain K = R^-1 B' X for u = u* - K z, z = [xi, xid].
Eigen::MatrixXd lqr(const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R);

}  // namespace sepdyn

namespace sepdyn {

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
