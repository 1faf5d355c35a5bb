#pragma once
// Private: CVODE's dense direct linear solver, with Eigen's LU.
//
// BDF's Newton iteration solves (I - gamma J) dx = r at every iteration. Debian 12's SUNDIALS
// 6.4.1 is compiled without optimisation (see vector_ops.hpp), and its dense triangular solves
// (SUNDlsMat_denseGETRS) were 11 % of paper case 2 with cvode-bdf. This solver keeps SUNDIALS'
// dense matrix (filled by CVODE's difference-quotient Jacobian) and factors it with
// Eigen::PartialPivLU: the same algorithm, LU with partial pivoting.
//
// A system's state is [p, r, a]: positions p whose rates are the first entries of r exactly
// (q' = qd), the rest r (rates, servo integrals, controller states), and quadratures a that feed
// nothing back (the work-energy account). When the matrix has that structure exactly (the rows
// of p are [I, -gamma I, 0], the columns of a those of I), the solver eliminates p and a and
// factors only the block of r: for paper case 1, 5 x 5 instead of 15 x 15. Any other matrix is
// factored whole, so a Jacobian that only approximates the structure (CVODE's difference
// quotients, whose q' = qd entries carry rounding) is solved as before.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace sepdyn::detail {

/// The block structure the solver looks for: the first `positions` entries are positions whose
/// rates are the next `positions` entries, and the last `quadratures` entries feed nothing back.
/// Zero and zero: no structure (every matrix factored whole).
struct StateStructure {
  long positions = 0;
  long quadratures = 0;
};

/// A direct linear solver for n x n SUNDIALS dense matrices. A matrix with a zero pivot fails
/// its set-up recoverably (SUNLS_LUFACT_FAIL), as SUNLinSol_Dense does: CVODE shrinks the step.
/// Free with SUNLinSolFree.
SUNLinearSolver make_dense_lu_solver(long n, SUNContext context, StateStructure structure = {});

/// CVODE's linear-system function for this solver (CVodeSetLinSysFn): A = I - gamma J, from a
/// Jacobian J the caller keeps (`new_jacobian`: J changed since the last call). When J has the
/// structure exactly (its rows of p [0, I, 0], its columns of a zero), the entries the solver
/// reads (the rows of r and a, the columns of p and r: 10 x 10 for paper case 1) are formed in
/// the solver and A is not written; CVODE's own function copies J into A and scales all n x n
/// entries at every set-up. Otherwise A is written whole, as CVODE's would. The entries are
/// CVODE's to the bit: -gamma J_ij, plus 1 on the diagonal. Allocation-free.
void form_linear_system(
    SUNLinearSolver solver, SUNMatrix J, bool new_jacobian, double gamma, SUNMatrix A);

/// Whether the last set-up found the structure and factored the reduced block (for tests).
bool dense_lu_solver_reduced(SUNLinearSolver solver);

}  // namespace sepdyn::detail
