#pragma once
/// \file
/// A Lyapunov estimate of the domain of attraction of a stable equilibrium.
///
/// With the closed loop's linearisation A (Hurwitz), V(z) = z' P z where A'P + PA = -Q is a
/// Lyapunov function of the linearisation. For the nonlinear dynamics in the contact mode's
/// minimal coordinates (see minimal_chart.hpp), Vdot(z) = 2 z' P f(z). The estimate is the
/// largest level set {V <= c} on which Vdot < 0 everywhere but at z = 0 *and* the contact mode
/// holds (every normal force > 0, every stuck contact inside its friction cone): inside it the
/// state cannot leave the set, so it converges to the equilibrium without losing contact.
///
/// c is found along rays from z = 0 (the first radius where either condition fails, by
/// marching and bisection), then checked on random samples inside the set; a sample that fails
/// shrinks c to below its level.

#include <string>

#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/minimal_chart.hpp"

namespace sepdyn {

/// Solves A'P + PA = -Q (A Hurwitz, Q symmetric) by the Bartels-Stewart method (SLICOT SB03MD).
/// Throws InputError if A has eigenvalues with lambda_i + lambda_j = 0 (no unique solution).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

struct LyapunovOptions {
  Eigen::MatrixXd Q;         ///< weight of -Vdot's quadratic part (empty: identity)
  int rays = 400;            ///< search directions (the coordinate axes +- and random ones)
  int samples = 4000;        ///< random checks inside the found set
  double search_radius = 3;  ///< largest |z| searched along a ray (rad, rad/s)
  unsigned seed = 1;
};

struct LyapunovEstimate {
  Eigen::MatrixXd P;  ///< 2k x 2k
  Eigen::MatrixXd Q;
  double level = 0.0;  ///< c: the estimate is {z' P z <= c}
  /// what bounds it: "Vdot >= 0", "<contact>: normal force <= 0", "<contact>: outside the
  /// friction cone", "dynamics not defined" or "search radius"
  std::string limited_by;
  Eigen::VectorXd limiting_point;  ///< z where the bound was met
  int rays = 0, samples = 0;
  int sample_violations = 0;  ///< samples that shrank c
  /// the set's semi-axes along each minimal coordinate and rate: sqrt(c (P^-1)_ii)
  Eigen::VectorXd extent;
};

/// The estimate for the chart's equilibrium (z = 0) with `A` the closed loop there. Throws
/// InputError if A is not Hurwitz.
LyapunovEstimate estimate_domain_of_attraction(const MinimalChart& chart,
                                               const Eigen::MatrixXd& A,
                                               const LyapunovOptions& options = {});

/// Why a point of the chart is outside where V may decrease: "" if Vdot(z) < 0 and the mode
/// holds there, else the reason (as in LyapunovEstimate::limited_by). Evaluates into ws.
std::string lyapunov_violation(const MinimalChart& chart,
                               const Eigen::MatrixXd& P,
                               const Eigen::VectorXd& z,
                               Workspace& ws);

}  // namespace sepdyn
