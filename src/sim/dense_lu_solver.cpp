// CVODE's dense direct linear solver, with Eigen's LU (see dense_lu_solver.hpp).

#include "dense_lu_solver.hpp"

#include <Eigen/LU>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

struct DenseLu {
  explicit DenseLu(Eigen::Index n) : lu(n), rhs(n) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: set-up and solve allocate nothing
  Eigen::VectorXd rhs;                      // b, when the solver is asked to solve in place
  long last_flag = 0;
};

DenseLu& content(SUNLinearSolver S) {
  return *static_cast<DenseLu*>(S->content);
}

SUNLinearSolver_Type type(SUNLinearSolver) {
  return SUNLINEARSOLVER_DIRECT;
}
SUNLinearSolver_ID id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
sunindextype last_flag(SUNLinearSolver S) {
  return content(S).last_flag;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  DenseLu& c = content(S);
  const Eigen::Index n = c.lu.rows();
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != n ||
      SUNDenseMatrix_Columns(A) != n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  // SUNDIALS stores dense matrices by columns, as Eigen does
  c.lu.compute(Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(A), n, n));
  c.last_flag = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (c.lu.matrixLU()(i, i) == 0.0) {  // LAPACK's info = i + 1
      c.last_flag = i + 1;
      return SUNLS_LUFACT_FAIL;
    }
  }
  return SUNLS_SUCCESS;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double) {
  DenseLu& c = content(S);
  const Eigen::Index n = c.lu.rows();
  Eigen::Map<Eigen::VectorXd> xv(NV_DATA_S(x), n);
  if (NV_DATA_S(x) == NV_DATA_S(b)) {
    c.rhs = xv;
    xv = c.lu.solve(c.rhs);
  } else {
    xv = c.lu.solve(Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(b), n));
  }
  c.last_flag = 0;
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete static_cast<DenseLu*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_dense_lu_solver(long n, SUNContext context) {
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  SEPDYN_DEMAND(S != nullptr);
  S->content = new DenseLu(n);
  S->ops->gettype = type;
  S->ops->getid = id;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  return S;
}

}  // namespace sepdyn::detail
