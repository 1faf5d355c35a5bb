// The dense direct solver CVODE's BDF uses (src/sim/dense_lu_solver.hpp) against SUNDIALS' own
// SUNLinSol_Dense: the same solutions of random well-conditioned systems, in place and out of
// place, repeated solves after one set-up, a recoverable failure on a singular matrix, and no
// heap allocation in set-up or solve; with the structure of a system's state (positions whose
// rates are states, quadratures that feed nothing back), the same solutions by blocks.

#include "dense_lu_solver.hpp"

#include <array>
#include <random>

#include "support/alloc_counter.hpp"
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace sepdyn::detail {
namespace {

class DenseLuSolver : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    SUNContext_Create(nullptr, &context_);
    const int n = GetParam();
    x_ = N_VNew_Serial(n, context_);
    b_ = N_VNew_Serial(n, context_);
    reference_x_ = N_VNew_Serial(n, context_);
    A_ = SUNDenseMatrix(n, n, context_);
    A_copy_ = SUNDenseMatrix(n, n, context_);
    ours_ = make_dense_lu_solver(n, context_);
    theirs_ = SUNLinSol_Dense(x_, A_copy_, context_);
  }
  void TearDown() override {
    SUNLinSolFree(ours_);
    SUNLinSolFree(theirs_);
    SUNMatDestroy(A_);
    SUNMatDestroy(A_copy_);
    N_VDestroy(x_);
    N_VDestroy(b_);
    N_VDestroy(reference_x_);
    SUNContext_Free(&context_);
  }
  // I - gamma J as CVODE forms it, J random: non-symmetric, pivoting needed for large gamma
  void random_matrix(double gamma) {
    const int n = GetParam();
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) SM_ELEMENT_D(A_, i, j) = (i == j ? 1.0 : 0.0) - gamma * u(rng_);
    }
    SUNMatCopy(A_, A_copy_);  // SUNLinSol_Dense factors in place
  }
  void random_rhs() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < GetParam(); ++i) NV_Ith_S(b_, i) = u(rng_);
  }
  SUNContext context_ = nullptr;
  N_Vector x_ = nullptr, b_ = nullptr, reference_x_ = nullptr;
  SUNMatrix A_ = nullptr, A_copy_ = nullptr;
  SUNLinearSolver ours_ = nullptr, theirs_ = nullptr;
  std::mt19937 rng_{3};
};

TEST_P(DenseLuSolver, SolvesAsSundialsDenseSolverDoes) {
  const int n = GetParam();
  EXPECT_EQ(SUNLinSolGetType(ours_), SUNLINEARSOLVER_DIRECT);
  for (const double gamma : {0.01, 0.5, 10.0}) {
    random_matrix(gamma);
    ASSERT_EQ(SUNLinSolSetup(ours_, A_), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSetup(theirs_, A_copy_), SUNLS_SUCCESS);
    for (int repeat = 0; repeat < 3; ++repeat) {  // one set-up, several Newton iterations
      random_rhs();
      ASSERT_EQ(SUNLinSolSolve(ours_, A_, x_, b_, 0.0), SUNLS_SUCCESS);
      N_VScale(1.0, b_, reference_x_);
      ASSERT_EQ(SUNLinSolSolve(theirs_, A_copy_, reference_x_, reference_x_, 0.0), SUNLS_SUCCESS);
      const double scale = N_VMaxNorm(reference_x_);
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(NV_Ith_S(x_, i), NV_Ith_S(reference_x_, i), 1e-13 * scale) << i;
      // the residual, against the matrix as CVODE left it (ours does not overwrite it)
      for (int i = 0; i < n; ++i) {
        double r = -NV_Ith_S(b_, i);
        for (int j = 0; j < n; ++j) r += SM_ELEMENT_D(A_, i, j) * NV_Ith_S(x_, j);
        EXPECT_NEAR(r, 0.0, 1e-13 * (1.0 + gamma) * scale);
      }
      // in place: x = b on entry
      N_VScale(1.0, b_, x_);
      ASSERT_EQ(SUNLinSolSolve(ours_, A_, x_, x_, 0.0), SUNLS_SUCCESS);
      for (int i = 0; i < n; ++i)
        EXPECT_NEAR(NV_Ith_S(x_, i), NV_Ith_S(reference_x_, i), 1e-13 * scale) << i;
    }
  }
}

TEST_P(DenseLuSolver, ASingularMatrixFailsRecoverably) {
  const int n = GetParam();
  random_matrix(0.5);
  for (int i = 0; i < n; ++i) SM_ELEMENT_D(A_, i, n - 1) = 0.0;  // a zero column
  EXPECT_EQ(SUNLinSolSetup(ours_, A_), SUNLS_LUFACT_FAIL);  // > 0: CVODE retries a smaller step
  EXPECT_EQ(SUNLinSolLastFlag(ours_), n);
  random_matrix(0.5);
  EXPECT_EQ(SUNLinSolSetup(ours_, A_), SUNLS_SUCCESS);
  EXPECT_EQ(SUNLinSolLastFlag(ours_), 0);
}

TEST_P(DenseLuSolver, SetUpAndSolveAllocateNothing) {
  random_matrix(0.5);
  random_rhs();
  test::AllocationCounter counter;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(SUNLinSolSetup(ours_, A_), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(ours_, A_, x_, b_, 0.0), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(ours_, A_, x_, x_, 0.0), SUNLS_SUCCESS);
  }
  const long during = counter.count();
  // the counter is live for what this could allocate: Eigen's storage
  SUNLinearSolver another = make_dense_lu_solver(GetParam(), context_);
  EXPECT_EQ(during, 0);
  EXPECT_GE(counter.count(), 1);
  SUNLinSolFree(another);
}

INSTANTIATE_TEST_SUITE_P(Sizes, DenseLuSolver, ::testing::Values(1, 10, 13, 40));

// A Jacobian for [p, r, a], structured as the unit-scaled one is (rows of p [0, I, 0], columns
// of a zero), or not
void jacobian_matrix(SUNMatrix J, long np, long na, bool structured, std::mt19937& rng) {
  const long n = SUNDenseMatrix_Rows(J);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (long j = 0; j < n; ++j) {
    for (long i = 0; i < n; ++i) {
      double v = u(rng);
      if (structured && i < np) v = j == np + i ? 1.0 : 0.0;
      if (structured && j >= n - na) v = 0.0;
      SM_ELEMENT_D(J, i, j) = v;
    }
  }
}

// I - gamma J for a state [p, r, a] with p' = the first np entries of r exactly and a feeding
// nothing back (J's columns of a zero), the rest of J random, as CVODE forms it
void structured_matrix(SUNMatrix M, long np, long na, double gamma, std::mt19937& rng) {
  jacobian_matrix(M, np, na, true, rng);
  const long n = SUNDenseMatrix_Rows(M);
  for (long j = 0; j < n; ++j) {
    for (long i = 0; i < n; ++i)
      SM_ELEMENT_D(M, i, j) = (i == j ? 1.0 : 0.0) - gamma * SM_ELEMENT_D(M, i, j);
  }
}

// The layouts the block tests run through (paper case 1: 5 coordinates and the account; a
// controller's states among r; no account), each with its vectors, matrices and our solver, and
// a second matrix beside A, freed with it
struct Blocks {
  Blocks(SUNContext context, const std::array<long, 3>& layout)
      : np(layout[0]),
        nr(layout[1]),
        na(layout[2]),
        n(layout[0] + layout[1] + layout[2]),
        A(SUNDenseMatrix(n, n, context)),
        B(SUNDenseMatrix(n, n, context)),
        x(N_VNew_Serial(n, context)),
        b(N_VNew_Serial(n, context)),
        reference(N_VNew_Serial(n, context)),
        ours(make_dense_lu_solver(n, context, {np, na})) {}
  ~Blocks() {
    SUNLinSolFree(ours);
    SUNMatDestroy(A);
    SUNMatDestroy(B);
    N_VDestroy(x);
    N_VDestroy(b);
    N_VDestroy(reference);
  }
  Blocks(const Blocks&) = delete;
  Blocks& operator=(const Blocks&) = delete;
  long np, nr, na, n;
  SUNMatrix A, B;
  N_Vector x, b, reference;
  SUNLinearSolver ours;
};
constexpr std::array<std::array<long, 3>, 3> kLayouts = {{{5, 5, 5}, {3, 6, 5}, {4, 4, 0}}};

class DenseLuSolverByBlocks : public ::testing::Test {
 protected:
  void SetUp() override { SUNContext_Create(nullptr, &context_); }
  void TearDown() override { SUNContext_Free(&context_); }
  SUNContext context_ = nullptr;
};

TEST_F(DenseLuSolverByBlocks, SolvesAsTheWholeMatrixDoesAndAllocatesNothing) {
  SUNContext context = context_;
  std::mt19937 rng(5);
  for (const auto& layout : kLayouts) {
    Blocks blocks(context, layout);
    const auto& [np, nr, na, n, A, copy, x, b, reference, ours] = blocks;
    SUNLinearSolver theirs = SUNLinSol_Dense(x, copy, context);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const double gamma : {0.01, 0.5, 10.0}) {
      structured_matrix(A, np, na, gamma, rng);
      SUNMatCopy(A, copy);
      for (long i = 0; i < n; ++i) NV_Ith_S(b, i) = u(rng);
      test::AllocationCounter counter;
      ASSERT_EQ(SUNLinSolSetup(ours, A), SUNLS_SUCCESS);
      EXPECT_TRUE(dense_lu_solver_reduced(ours));
      ASSERT_EQ(SUNLinSolSolve(ours, A, x, b, 0.0), SUNLS_SUCCESS);
      EXPECT_EQ(counter.count(), 0);
      ASSERT_EQ(SUNLinSolSetup(theirs, copy), SUNLS_SUCCESS);
      N_VScale(1.0, b, reference);
      ASSERT_EQ(SUNLinSolSolve(theirs, copy, reference, reference, 0.0), SUNLS_SUCCESS);
      const double scale = N_VMaxNorm(reference);
      for (long i = 0; i < n; ++i)
        EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(reference, i), 1e-12 * scale) << i << " " << gamma;
      // in place
      N_VScale(1.0, b, x);
      ASSERT_EQ(SUNLinSolSolve(ours, A, x, x, 0.0), SUNLS_SUCCESS);
      for (long i = 0; i < n; ++i)
        EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(reference, i), 1e-12 * scale) << i;
    }
    // a position row that is not exactly [I, -gamma I, 0] (difference quotients' rounding): the
    // whole matrix, and the same answer
    structured_matrix(A, np, na, 0.5, rng);
    SM_ELEMENT_D(A, 0, np) *= 1.0 + 1e-15;
    SUNMatCopy(A, copy);
    ASSERT_EQ(SUNLinSolSetup(ours, A), SUNLS_SUCCESS);
    EXPECT_FALSE(dense_lu_solver_reduced(ours));
    ASSERT_EQ(SUNLinSolSolve(ours, A, x, b, 0.0), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSetup(theirs, copy), SUNLS_SUCCESS);
    N_VScale(1.0, b, reference);
    ASSERT_EQ(SUNLinSolSolve(theirs, copy, reference, reference, 0.0), SUNLS_SUCCESS);
    for (long i = 0; i < n; ++i)
      EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(reference, i), 1e-12 * N_VMaxNorm(reference));
    // a singular block (a zero row of r) fails recoverably
    structured_matrix(A, np, na, 0.5, rng);
    for (long j = 0; j < n - na; ++j) SM_ELEMENT_D(A, np + nr - 1, j) = 0.0;
    EXPECT_EQ(SUNLinSolSetup(ours, A), SUNLS_LUFACT_FAIL);
    EXPECT_TRUE(dense_lu_solver_reduced(ours));
    SUNLinSolFree(theirs);
  }
}

// form_linear_system against CVODE's own linear system (J copied, then SUNMatScaleAddI): the same
// answers to the bit, whether the structured blocks are formed in the solver or A is written
TEST_F(DenseLuSolverByBlocks, FormsTheLinearSystemAsCvodeDoes) {
  SUNContext context = context_;
  std::mt19937 rng(11);
  for (const auto& layout : kLayouts) {
    Blocks blocks(context, layout);
    const auto& [np, nr, na, n, A, cvodes, x, b, reference, ours] = blocks;
    SUNMatrix J = SUNDenseMatrix(n, n, context);
    SUNLinearSolver cvode_path = make_dense_lu_solver(n, context, {np, na});
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const bool structured : {true, false}) {
      jacobian_matrix(J, np, na, structured, rng);
      bool new_jacobian = true;
      for (const double gamma : {0.01, 0.5, 10.0}) {  // one J, set-ups at several gammas
        SUNMatCopy(J, cvodes);
        SUNMatScaleAddI(-gamma, cvodes);
        for (long i = 0; i < n * n; ++i) SUNDenseMatrix_Data(A)[i] = -1.0;  // stale entries
        test::AllocationCounter counter;
        form_linear_system(ours, J, new_jacobian, gamma, A);
        new_jacobian = false;
        ASSERT_EQ(SUNLinSolSetup(ours, A), SUNLS_SUCCESS);
        EXPECT_EQ(counter.count(), 0);
        EXPECT_EQ(dense_lu_solver_reduced(ours), structured);
        if (!structured) {
          for (long i = 0; i < n * n; ++i)
            ASSERT_EQ(SUNDenseMatrix_Data(A)[i], SUNDenseMatrix_Data(cvodes)[i]) << i;
        }
        ASSERT_EQ(SUNLinSolSetup(cvode_path, cvodes), SUNLS_SUCCESS);
        for (long i = 0; i < n; ++i) NV_Ith_S(b, i) = u(rng);
        ASSERT_EQ(SUNLinSolSolve(ours, A, x, b, 0.0), SUNLS_SUCCESS);
        ASSERT_EQ(SUNLinSolSolve(cvode_path, cvodes, reference, b, 0.0), SUNLS_SUCCESS);
        for (long i = 0; i < n; ++i)
          EXPECT_EQ(NV_Ith_S(x, i), NV_Ith_S(reference, i)) << i << " " << gamma;
      }
    }
    SUNLinSolFree(cvode_path);
    SUNMatDestroy(J);
  }
}

}  // namespace
}  // namespace sepdyn::detail
