#pragma once
// Private: the Jacobian of x' = f(t, x) that CVODE's BDF Newton iteration uses, by forward
// differences of the right-hand side.
//
// CVODE's own difference quotients perturb x_j by max(sqrt(eps) |x_j|, minInc / ewt_j), an
// increment that shrinks with the state and with the tolerance. A contact-constrained body at
// rest has rates of 1e-13 rad/s, and at atol = 1e-11 CVODE perturbs them by about 1e-21; but its
// accelerations are the small difference of large forces (the supports against gravity) and
// carry round-off of 1e-15, so those columns were noise a million times the true entries (paper
// case 1: 134 failed Newton iterations at kp = 300). Here the increment is sqrt(eps) max(|x_j|, 1)
// in the state's own units (m, rad, m/s, rad/s, the servo integrals and the controller's
// states): a relative step for large entries, 1.5e-8 of a unit for small ones.

#include "integrators.hpp"
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace sepdyn::detail {

/// Writes the difference-quotient Jacobian of the context's system at (t, x), where its
/// right-hand side is fx, into the n x n dense matrix J. The work-energy account's columns are
/// zero without an evaluation: nothing reads the account (System::account_offset). x is
/// restored. Returns what evaluate_rhs returned for the first column that failed (1: retry
/// with a smaller step, -1: stop), else 0. Allocation-free.
int difference_jacobian(RhsContext& context, double t, double* x, const double* fx, SUNMatrix J);

}  // namespace sepdyn::detail
