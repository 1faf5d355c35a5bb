#include "schur_solve.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace sepdyn {
namespace {

// Small dense LDL^T (L unit lower) with compile-time sizes. Eigen's LLT, even on fixed-size
// matrices, solves matrix right-hand sides through its blocked triangular kernels, whose set-up
// dominates at N <= 8 (measured: 0.45 us of a 0.9 us right-hand side); these loops unroll
// completely. LDL^T rather than LL^T: a factorisation at these sizes is bound by the latency of
// its chain of pivots, and LDL^T's chain has one division per pivot where LL^T's has a square
// root and a division; the substitutions with a unit L divide nothing.
template <int N>
struct SmallLdlt {
  Eigen::Matrix<double, N, N> L;  // strictly lower triangle (unit diagonal implied)
  Eigen::Matrix<double, N, 1> pivot, inverse_pivot;  // D and D^-1

  // false unless every pivot is positive (A symmetric positive definite)
  bool factor(const Eigen::Matrix<double, N, N>& A) {
    L = A;
    Eigen::Matrix<double, N, 1> t = Eigen::Matrix<double, N, 1>::Zero();  // row j of L times D
    for (int j = 0; j < N; ++j) {
      double d = L(j, j);
      for (int k = 0; k < j; ++k) {
        t[k] = L(j, k) * pivot[k];
        d -= L(j, k) * t[k];
      }
      if (!(d > 0.0)) return false;
      pivot[j] = d;
      inverse_pivot[j] = 1.0 / d;
      for (int i = j + 1; i < N; ++i) {
        double v = L(i, j);
        for (int k = 0; k < j; ++k) v -= L(i, k) * t[k];
        L(i, j) = v * inverse_pivot[j];
      }
    }
    return true;
  }
  // b = L^-1 b, for each column
  template <int K>
  void forward(Eigen::Matrix<double, N, K>& b) const {
    for (int c = 0; c < K; ++c) {
      for (int i = 1; i < N; ++i) {
        double v = b(i, c);
        for (int k = 0; k < i; ++k) v -= L(i, k) * b(k, c);
        b(i, c) = v;
      }
    }
  }
  // b = L^-T D^-1 b
  void backward(Eigen::Matrix<double, N, 1>& b) const {
    for (int i = N - 1; i >= 0; --i) {
      double v = b[i] * inverse_pivot[i];
      for (int k = i + 1; k < N; ++k) v -= L(k, i) * b[k];
      b[i] = v;
    }
  }
};

// fixed sizes: N dynamic coordinates, R constraint rows. With M = L D L^T, V = L^-1 J^T and
// g = L^-1 f: the Schur complement J M^-1 J^T = V^T D^-1 V, J M^-1 f = V^T D^-1 g, and the
// accelerations M^-1 (f + J^T lambda) = L^-T D^-1 (g + V lambda): R + 1 forward substitutions
// and one backward.
template <int N, int R>
SolveStatus solve_fixed(ConstrainedData& out) {
  SmallLdlt<N> M;
  if (!M.factor(out.mass_dd.template topLeftCorner<N, N>())) {
    return SolveStatus::MassMatrixNotPositiveDefinite;
  }
  Eigen::Matrix<double, N, 1> g = out.free_force.template head<N>();
  M.forward(g);
  if constexpr (R > 0) {
    Eigen::Matrix<double, N, R> V = out.jacobian.template topLeftCorner<R, N>().transpose();
    M.forward(V);
    const Eigen::Matrix<double, N, R> DV = M.inverse_pivot.asDiagonal() * V;
    SmallLdlt<R> S;
    if (!S.factor(V.transpose() * DV)) return SolveStatus::ConstraintsSingular;
    Eigen::Matrix<double, R, 1> lambda = -(DV.transpose() * g + out.rhs.template head<R>());
    S.forward(lambda);
    S.backward(lambda);
    g += V * lambda;
    out.lambda = lambda;
  } else {
    out.lambda.resize(0);
  }
  M.backward(g);
  out.free_acceleration = g;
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
