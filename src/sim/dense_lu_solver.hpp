#pragma once
// Private: CVODE's dense direct linear solver, with Eigen's LU.
//
// BDF's Newton iteration solves (I - gamma J) dx = r at every iteration. Debian 12's SUNDIALS
// 6.4.1 is compiled without optimisation (see vector_ops.hpp), and its dense triangular solves
// (SUNDlsMat_denseGETRS) were 11 % of paper case 2 with cvode-bdf. This solver keeps SUNDIALS'
// dense matrix (filled by CVODE's difference-quotient Jacobian) and factors it with
// Eigen::PartialPivLU: the same algorithm, LU with partial pivoting.

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace sepdyn::detail {

/// A direct linear solver for n x n SUNDIALS dense matrices. A matrix with a zero pivot fails
/// its set-up recoverably (SUNLS_LUFACT_FAIL), as SUNLinSol_Dense does: CVODE shrinks the step.
/// Free with SUNLinSolFree.
SUNLinearSolver make_dense_lu_solver(long n, SUNContext context);

}  // namespace sepdyn::detail
