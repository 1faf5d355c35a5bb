// CVODE's dense direct linear solver, with Eigen's LU (see dense_lu_solver.hpp).

#include "dense_lu_solver.hpp"

#include <Eigen/LU>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

using ConstMap = Eigen::Map<const Eigen::MatrixXd>;

struct DenseLu {
  DenseLu(Eigen::Index size, StateStructure s)
      : n(size),
        np(s.positions),
        na(s.quadratures),
        lu(size),
        rhs(size),
        reduced_lu(size - s.positions - s.quadratures),
        reduced(size - s.positions - s.quadratures, size - s.positions - s.quadratures),
        reduced_rhs(size - s.positions - s.quadratures),
        formed(Eigen::MatrixXd::Zero(size, size)) {}
  Eigen::Index n, np, na;                   // size, positions, quadratures
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: set-up and solve allocate nothing
  Eigen::VectorXd rhs;                      // b, kept while x is written
  // the structured path: S = M_rr - c M_rp E (E: the rates of p among r), factored
  Eigen::PartialPivLU<Eigen::MatrixXd> reduced_lu;
  Eigen::MatrixXd reduced;
  Eigen::VectorXd reduced_rhs;
  double rate_entry = 0.0;  // c = -gamma: M(i, np + i) for every position row i
  bool structured = false;
  long last_flag = 0;
  // form_linear_system's: the entries of I - gamma J the structured path reads, whether the kept
  // J has the structure, and whether the next set-up is of `formed` (else of A)
  Eigen::MatrixXd formed;
  double formed_rate_entry = 0.0;
  bool jacobian_structured = false;
  bool is_formed = false;
  const double* factored = nullptr;  // the set-up's matrix: A's data, or `formed`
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

// Rows of p exactly [d I, e I, 0] and the columns of a exactly those of d I: Newton's matrix
// I - gamma J has d = 1, e = -gamma; the Jacobian J itself d = 0, e = 1.
bool has_layout(const DenseLu& c, const ConstMap& M, double d, double e) {
  if (c.np == 0 && c.na == 0) return false;
  for (Eigen::Index j = 0; j < c.n; ++j) {
    for (Eigen::Index i = 0; i < c.np; ++i) {
      const double expected = i == j ? d : j == c.np + i ? e : 0.0;
      if (M(i, j) != expected) return false;
    }
  }
  for (Eigen::Index j = c.n - c.na; j < c.n; ++j) {
    for (Eigen::Index i = 0; i < c.n; ++i) {
      if (M(i, j) != (i == j ? d : 0.0)) return false;
    }
  }
  return true;
}

// Newton's matrix with the structure; its rate entry e = M(0, np)
bool has_structure(const DenseLu& c, const ConstMap& M, double& rate_entry) {
  rate_entry = c.np > 0 ? M(0, c.np) : 0.0;
  return has_layout(c, M, 1.0, rate_entry);
}

// -gamma J_ij, plus 1 on the diagonal, in SUNMatScaleAddI's order (a product, then the sum)
inline double scaled_entry(double k, double jacobian, bool diagonal) {
  double v = k * jacobian;
  if (diagonal) v += 1.0;
  return v;
}

// A zero pivot of a factored LU: LAPACK's info (index + 1), or 0.
long zero_pivot(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu, Eigen::Index offset) {
  for (Eigen::Index i = 0; i < lu.rows(); ++i) {
    if (lu.matrixLU()(i, i) == 0.0) return offset + i + 1;
  }
  return 0;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  DenseLu& c = content(S);
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != c.n ||
      SUNDenseMatrix_Columns(A) != c.n) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  // SUNDIALS stores dense matrices by columns, as Eigen does
  c.factored = c.is_formed ? c.formed.data() : SUNDenseMatrix_Data(A);
  const ConstMap M(c.factored, c.n, c.n);
  if (c.is_formed) {
    c.structured = true;
    c.rate_entry = c.formed_rate_entry;
    c.is_formed = false;
  } else {
    c.structured = has_structure(c, M, c.rate_entry);
  }
  if (c.structured) {
    // with dp = r_p - c dv: (M_rr - c M_rp E) dr = r_r - M_rp r_p
    const Eigen::Index m = c.n - c.np - c.na;
    c.reduced = M.block(c.np, c.np, m, m);
    c.reduced.leftCols(c.np) -= c.rate_entry * M.block(c.np, 0, m, c.np);
    c.reduced_lu.compute(c.reduced);
    c.last_flag = zero_pivot(c.reduced_lu, c.np);
  } else {
    c.lu.compute(M);
    c.last_flag = zero_pivot(c.lu, 0);
  }
  return c.last_flag == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, double) {
  DenseLu& c = content(S);
  Eigen::Map<Eigen::VectorXd> xv(NV_DATA_S(x), c.n);
  c.rhs = Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(b), c.n);  // x may be b
  if (!c.structured) {
    xv = c.lu.solve(c.rhs);
    c.last_flag = 0;
    return SUNLS_SUCCESS;
  }
  // the matrix of the set-up (CVODE changes A only there)
  const ConstMap M(c.factored, c.n, c.n);
  const Eigen::Index m = c.n - c.np - c.na, a = c.n - c.na;
  c.reduced_rhs = c.rhs.segment(c.np, m);
  c.reduced_rhs.noalias() -= M.block(c.np, 0, m, c.np) * c.rhs.head(c.np);
  auto dr = xv.segment(c.np, m);
  dr = c.reduced_lu.solve(c.reduced_rhs);
  xv.head(c.np) = c.rhs.head(c.np) - c.rate_entry * dr.head(c.np);
  xv.tail(c.na) = c.rhs.tail(c.na);
  xv.tail(c.na).noalias() -= M.block(a, 0, c.na, a) * xv.head(a);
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

SUNLinearSolver make_dense_lu_solver(long n, SUNContext context, StateStructure structure) {
  SEPDYN_DEMAND(structure.positions >= 0 && structure.quadratures >= 0 &&
                2 * structure.positions + structure.quadratures <= n);
  if (structure.quadratures == n) structure = {};  // no block left to factor
  SUNLinearSolver S = SUNLinSolNewEmpty(context);
  SEPDYN_DEMAND(S != nullptr);
  S->content = new DenseLu(n, structure);
  S->ops->gettype = type;
  S->ops->getid = id;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = last_flag;
  S->ops->free = free_solver;
  return S;
}

void form_linear_system(
    SUNLinearSolver solver, SUNMatrix J, bool new_jacobian, double gamma, SUNMatrix A) {
  DenseLu& c = content(solver);
  const ConstMap Jm(SUNDenseMatrix_Data(J), c.n, c.n);
  if (new_jacobian) c.jacobian_structured = has_layout(c, Jm, 0.0, 1.0);
  const double k = -gamma;
  if (c.jacobian_structured) {
    // the rows of r and a, the columns of p and r: what set-up and solve read
    const Eigen::Index a = c.n - c.na;
    for (Eigen::Index j = 0; j < a; ++j) {
      for (Eigen::Index i = c.np; i < c.n; ++i) c.formed(i, j) = scaled_entry(k, Jm(i, j), i == j);
    }
    c.formed_rate_entry = scaled_entry(k, 1.0, false);
    c.is_formed = true;
    return;
  }
  Eigen::Map<Eigen::MatrixXd> M(SUNDenseMatrix_Data(A), c.n, c.n);
  for (Eigen::Index j = 0; j < c.n; ++j) {
    for (Eigen::Index i = 0; i < c.n; ++i) M(i, j) = scaled_entry(k, Jm(i, j), i == j);
  }
  c.is_formed = false;
}

bool dense_lu_solver_reduced(SUNLinearSolver solver) {
  return content(solver).structured;
}

}  // namespace sepdyn::detail
