#include "schur_solve.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace sepdyn {
namespace {

// Small dense Cholesky with compile-time sizes. Eigen's LLT, even on fixed-size matrices, solves
// matrix right-hand sides through its blocked triangular kernels, whose set-up dominates at
// N <= 8 (measured: 0.45 us of a 0.9 us right-hand side); these loops unroll completely.
template <int N>
bool cholesky_in_place(Eigen::Matrix<double, N, N>& A) {
  for (int j = 0; j < N; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    A(j, j) = d;
    for (int i = j + 1; i < N; ++i) {
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= A(i, k) * A(j, k);
      A(i, j) = v / d;
    }
  }
  return true;
}

// x = (L L^T)^-1 b, in place, for each column of b
template <int N, int K>
void cholesky_solve(const Eigen::Matrix<double, N, N>& L, Eigen::Matrix<double, N, K>& b) {
  for (int c = 0; c < K; ++c) {
    for (int i = 0; i < N; ++i) {
      double v = b(i, c);
      for (int k = 0; k < i; ++k) v -= L(i, k) * b(k, c);
      b(i, c) = v / L(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {
      double v = b(i, c);
      for (int k = i + 1; k < N; ++k) v -= L(k, i) * b(k, c);
      b(i, c) = v / L(i, i);
    }
  }
}

// fixed sizes: N dynamic coordinates, R constraint rows
template <int N, int R>
SolveStatus solve_fixed(ConstrainedData& out) {
  Eigen::Matrix<double, N, N> L = out.mass_dd.template topLeftCorner<N, N>();
  if (!cholesky_in_place(L)) return SolveStatus::MassMatrixNotPositiveDefinite;
  Eigen::Matrix<double, N, 1> a = out.free_force.template head<N>();
  cholesky_solve(L, a);
  if constexpr (R > 0) {
    const Eigen::Matrix<double, R, N> J = out.jacobian.template topLeftCorner<R, N>();
    Eigen::Matrix<double, N, R> Y = J.transpose();
    cholesky_solve(L, Y);
    Eigen::Matrix<double, R, R> A = J * Y;
    if (!cholesky_in_place(A)) return SolveStatus::ConstraintsSingular;
    Eigen::Matrix<double, R, 1> lambda = -(J * a + out.rhs.template head<R>());
    cholesky_solve(A, lambda);
    a += Y * lambda;
    out.lambda = lambda;
  } else {
    out.lambda.resize(0);
  }
  out.free_acceleration = a;
  return SolveStatus::Ok;
}

SolveStatus solve_dynamic(ConstrainedData& out) {
  out.mass_llt.compute(out.mass_dd);
  if (out.mass_llt.info() != Eigen::Success) return SolveStatus::MassMatrixNotPositiveDefinite;
  out.free_acceleration = out.mass_llt.solve(out.free_force);
  if (out.num_rows == 0) {
    out.lambda.resize(0);
    return SolveStatus::Ok;
  }
  // minv_jt holds M^-1 W^T (= M^-1 J^T when no contact slides)
  out.minv_jt = out.mass_llt.solve(out.force_directions.transpose());
  out.schur.noalias() = out.jacobian * out.minv_jt;
  out.rhs.noalias() += out.jacobian * out.free_acceleration;
  if (out.symmetric) {
    out.schur_llt.compute(out.schur);
    if (out.schur_llt.info() != Eigen::Success) return SolveStatus::ConstraintsSingular;
    out.lambda = -out.schur_llt.solve(out.rhs);
  } else {
    out.schur_lu.compute(out.schur);
    // a sliding contact's J M^-1 W^T may be singular or change sign (Painleve): reject it
    if (!(std::abs(out.schur_lu.determinant()) > 1e-300)) return SolveStatus::ConstraintsSingular;
    out.lambda = -out.schur_lu.solve(out.rhs);
  }
  out.free_acceleration.noalias() += out.minv_jt * out.lambda;
  return SolveStatus::Ok;
}

using Kernel = SolveStatus (*)(ConstrainedData&);
constexpr int kFixedN = 8;  // up to 8 dynamic coordinates
constexpr int kFixedR = 4;  // and 0, 2 or 4 rows (one or two stuck contacts)

template <int N, int... R>
constexpr std::array<Kernel, sizeof...(R)> kernels_for(std::integer_sequence<int, R...>) {
  return {&solve_fixed<N, 2 * R>...};
}

template <int... N>
constexpr auto kernel_table(std::integer_sequence<int, N...>) {
  return std::array{kernels_for<N + 1>(std::make_integer_sequence<int, kFixedR / 2 + 1>())...};
}

constexpr auto kKernels = kernel_table(std::make_integer_sequence<int, kFixedN>());

}  // namespace

SolveStatus schur_solve(ConstrainedData& out) {
  const auto n = out.mass_dd.rows();
  const int rows = out.num_rows;
  if (out.symmetric && n >= 1 && n <= kFixedN && rows <= kFixedR && rows % 2 == 0) {
    return kKernels[n - 1][rows / 2](out);
  }
  return solve_dynamic(out);
}

}  // namespace sepdyn
