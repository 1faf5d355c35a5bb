#pragma once
// Private: the linear algebra of Eq. 8 on assembled M_dd, f_d, J_d and the constraint rhs.

#include <optional>

#include "sepdyn/contact/constrained_dynamics.hpp"

namespace sepdyn {

/// From out.mass_dd, out.free_force, out.jacobian, out.rhs (num_rows rows), computes
/// out.free_acceleration (the dynamic accelerations) and out.lambda:
///   M a0 = f,  (J M^-1 J^T) lambda = -(J a0 + rhs),  a = a0 + M^-1 J^T lambda.
/// Small sizes run in loops unrolled at compile time, the rest on Eigen's fixed-capacity
/// dynamic types.
SolveStatus schur_solve(ConstrainedData& out);

/// A contact's rows' right-hand side in Eq. 8 before the prescribed columns' J_p betadd: Jdot qd
/// plus Baumgarte's 2 alpha gdot + alpha^2 g, the tangential gap measured from `anchor` (a stuck
/// contact is held where it stuck). Both assemblies, the general and the stuck fast path's.
inline Vector2 stabilised_bias(const ContactKinematics& k, double anchor, double alpha) {
  const Vector2 gap(k.gap[0] - anchor, k.gap[1]);
  return k.bias + 2.0 * alpha * k.gap_rate + alpha * alpha * gap;
}

/// Whether a partially pivoted LU may be of a singular matrix: its reciprocal condition
/// estimate or its smallest pivot against its largest at most `threshold`. The estimate alone
/// misses singular matrices: a rider's heel and toe stuck on a board held by wheels that resist
/// rolling gave an exactly zero pivot and an estimate of 0.07. Eigen's substitution skips a zero
/// pivot's division, so the solve is then finite: one particular solution of many.
template <typename Lu>
bool may_be_singular(const Lu& lu, double threshold) {
  const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
  return !(lu.rcond() > threshold) || !(pivots.minCoeff() > threshold * pivots.maxCoeff());
}

/// The inputs of Eq. 8 when every contact is stuck (out.contacts already computed).
struct StuckSystem {
  const MatrixN* mass_matrix;  ///< M (n x n)
  const VectorN* bias;         ///< h
  const VectorN* tau;
  const VectorN* qdd_prescribed;
  const ModeSet* modes;
  double baumgarte;
};

/// Assembles M_dd, f_d, J_d and the rhs and solves them in one pass on compile-time sizes, when
/// the dynamic coordinates come first in q and the sizes are small (nullopt otherwise: nothing
/// done). Fills the outputs of schur_solve (free_acceleration, lambda) and num_rows, symmetric,
/// but not the assembled system (out.assembled stays false).
std::optional<SolveStatus> assemble_and_solve_stuck(const StuckSystem& in, ConstrainedData& out);

}  // namespace sepdyn
