#include "schur_solve.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace sepdyn {
namespace {

// A Schur pivot this small against its diagonal entry means a row that the others determine (two
// stuck corners of a box on a plane hold one slip twice): rounding, not stiffness.
constexpr double kRedundantPivot = 1e-10;

// Small dense LDL^T (L unit lower) with compile-time sizes, in scalar loops on plain arrays.
// Eigen's LLT, even on fixed-size matrices, solves matrix right-hand sides through its blocked
// triangular kernels, whose set-up dominates at N <= 8 (measured: 0.45 us of a 0.9 us right-hand
// side), and its fixed-size products form whole matrices where Eq. 8 needs one triangle; these
// loops unroll completely (GCC leaves triangular loops rolled unless told). LDL^T rather than
// LL^T: one division per pivot instead of a square root and a division, and the substitutions
// with a unit L divide nothing.
template <int N>
struct SmallLdlt {
  double l[N][N];  // l[i][k], k < i: the strictly lower triangle, by rows
  double inverse_pivot[N];

  // a(i, j) for j <= i: the lower triangle of a symmetric matrix. false unless every pivot is
  // above `relative` times its diagonal entry (positive definite, and not within rounding of
  // singular when relative > 0)
  template <typename Lower>
  bool factor(const Lower& a, double relative = 0.0) {
    double t[N];  // row j of L times D
#pragma GCC unroll 8
    for (int j = 0; j < N; ++j) {
      const double diagonal = a(j, j);
      double d = diagonal;
#pragma GCC unroll 8
      for (int k = 0; k < j; ++k) {
        t[k] = l[j][k] * pivot[k];
        d -= l[j][k] * t[k];
      }
      if (!(d > relative * diagonal)) return false;
      pivot[j] = d;
      inverse_pivot[j] = 1.0 / d;
#pragma GCC unroll 8
      for (int i = j + 1; i < N; ++i) {
        double v = a(i, j);
#pragma GCC unroll 8
        for (int k = 0; k < j; ++k) v -= l[i][k] * t[k];
        l[i][j] = v * inverse_pivot[j];
      }
    }
    return true;
  }
  // b = L^-1 b
  void forward(double* b) const {
#pragma GCC unroll 8
    for (int i = 1; i < N; ++i) {
      double v = b[i];
#pragma GCC unroll 8
      for (int k = 0; k < i; ++k) v -= l[i][k] * b[k];
      b[i] = v;
    }
  }
  // b = L^-T D^-1 b
  void backward(double* b) const {
#pragma GCC unroll 8
    for (int i = N - 1; i >= 0; --i) {
      double v = b[i] * inverse_pivot[i];
#pragma GCC unroll 8
      for (int k = i + 1; k < N; ++k) v -= l[k][i] * b[k];
      b[i] = v;
    }
  }

 private:
  double pivot[N];
};

// fixed sizes: N dynamic coordinates, R constraint rows. With M = L D L^T, V = L^-1 J^T and
// g = L^-1 f: the Schur complement J M^-1 J^T = V^T D^-1 V (one triangle formed), J M^-1 f =
// V^T D^-1 g, and the accelerations M^-1 (f + J^T lambda) = L^-T D^-1 (g + V lambda): R + 1
// forward substitutions and one backward. The inputs are read through accessors, mass(i, j)
// (j <= i), jacobian(r, i), and the arrays force[N], rhs[R], so that nothing is copied to
// hand them over.
template <int N, int R, typename Mass, typename Jacobian>
SolveStatus solve_small(const Mass& mass,
                        const double* force,
                        const Jacobian& jacobian,
                        const double* rhs,
                        ConstrainedData& out) {
  SmallLdlt<N> M;
  if (!M.factor(mass)) return SolveStatus::MassMatrixNotPositiveDefinite;
  double g[N];
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) g[i] = force[i];
  M.forward(g);
  out.lambda.resize(R);
  if constexpr (R > 0) {
    double v[R][N];   // column r of V, i.e. L^-1 times row r of J
    double dv[R][N];  // D^-1 V
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
#pragma GCC unroll 8
      for (int i = 0; i < N; ++i) v[r][i] = jacobian(r, i);
      M.forward(v[r]);
#pragma GCC unroll 8
      for (int i = 0; i < N; ++i) dv[r][i] = M.inverse_pivot[i] * v[r][i];
    }
    double lambda[R];
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      double b = rhs[r];
#pragma GCC unroll 8
      for (int i = 0; i < N; ++i) b += dv[r][i] * g[i];
      lambda[r] = -b;
    }
    SmallLdlt<R> S;
    const auto schur = [&](int r, int c) {
      double s = 0.0;
#pragma GCC unroll 8
      for (int i = 0; i < N; ++i) s += v[r][i] * dv[c][i];
      return s;
    };
    if (!S.factor(schur, kRedundantPivot)) return SolveStatus::ConstraintsSingular;
    S.forward(lambda);
    S.backward(lambda);
#pragma GCC unroll 8
    for (int r = 0; r < R; ++r) {
      out.lambda[r] = lambda[r];
#pragma GCC unroll 8
      for (int i = 0; i < N; ++i) g[i] += v[r][i] * lambda[r];
    }
  }
  M.backward(g);
  out.free_acceleration.resize(N);
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) out.free_acceleration[i] = g[i];
  return SolveStatus::Ok;
}

// the assembled system in out (the general path)
template <int N, int R>
SolveStatus solve_fixed(ConstrainedData& out) {
  const MatrixN& mass = out.mass_dd;
  const MatrixCN& jacobian = out.jacobian;
  return solve_small<N, R>([&](int i, int j) { return mass(i, j); }, out.free_force.data(),
                           [&](int r, int i) { return jacobian(r, i); }, out.rhs.data(), out);
}

// Assembly and solve in one, on compile-time sizes: N dynamic coordinates first in q (the
// prescribed ones after them), R / 2 contacts, all stuck (rows 2c, 2c + 1 are contact c's).
// M and the contacts' Jacobians are read where they are; only f_d and the rows' right-hand
// side are formed.
template <int N, int R>
SolveStatus assemble_and_solve_fixed(const StuckSystem& in, ConstrainedData& out) {
  const MatrixN& M = *in.mass_matrix;
  const int n = static_cast<int>(M.rows());
  const double* tau = in.tau->data();
  const double* h = in.bias->data();
  const double* qdd = in.qdd_prescribed->data();
  double force[N];
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) force[i] = tau[i] - h[i];
  // the prescribed columns one by one: a general matrix-vector kernel's set-up dominates here
  for (int k = N; k < n; ++k) {
#pragma GCC unroll 8
    for (int i = 0; i < N; ++i) force[i] -= M(i, k) * qdd[k];
  }
  double rhs[R > 0 ? R : 1];
  const double a = in.baumgarte;
  for (int c = 0; c < R / 2; ++c) {
    const ContactKinematics& ck = out.contacts[static_cast<std::size_t>(c)];
    Vector2 r = stabilised_bias(ck, in.modes->anchor[static_cast<std::size_t>(c)], a);
    for (int k = N; k < n; ++k) r += ck.jacobian.col(k) * qdd[k];
    rhs[2 * c] = r[0];
    rhs[2 * c + 1] = r[1];
  }
  const auto jacobian = [&](int r, int i) {
    return out.contacts[static_cast<std::size_t>(r / 2)].jacobian(r % 2, i);
  };
  return solve_small<N, R>([&](int i, int j) { return M(i, j); }, force, jacobian, rhs, out);
}

// The dimension k of S's null space, from schur_eigen holding S (symmetric) or S'S: its
// eigenvalues ascend, and the first k eigenvectors span it. (S'S's null eigenvalues come out at
// its round-off, as S's do: one threshold for both.)
int null_dimension(const ConstrainedData& out) {
  const auto& values = out.schur_eigen.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  int k = 0;
  while (k < out.num_rows && std::abs(values[k]) <= kRedundantPivot * largest) ++k;
  return k;
}

// Of the forces that give the motion (lambda + N z, N the null space of J M^-1 W^T: internal
// forces, such as two stuck corners pulling against each other), the one whose shears follow the
// normal forces: min sum over stuck contacts of t_c^2 / n_c, plus the normals' change squared
// over the largest normal (the least-norm normals stay where the null space allows, and z is
// unique). With the total shear T fixed by the motion, t_c / n_c is then the same at every
// corner, T / N, and a box on a tilting plane slips as a whole, at tan(phi) = mu, not corner by
// corner. Returns false when a null direction would move the system (not internal forces: the
// motion itself is not unique). The null space is the one the least-norm solve left in
// null_basis (of S when symmetric, else of S'S, the same right null space).
bool split_shear_by_normals(ConstrainedData& out) {
  const int rows = out.num_rows;
  const auto k = out.null_basis.cols();
  if (k == 0) return true;
  const MatrixC& null = out.null_basis;
  // internal forces only: W' z = 0, so M^-1 W' z = 0 (to round-off against the forces' effect)
  const double moved = (out.minv_jt * null).cwiseAbs().maxCoeff();
  if (moved > 1e-8 * std::max(1.0, out.minv_jt.cwiseAbs().maxCoeff())) return false;
  double normal_scale = 0.0;
  for (int r = 0; r < rows; ++r)
    if (out.row_axis[static_cast<std::size_t>(r)] == 1)
      normal_scale = std::max(normal_scale, std::abs(out.lambda[r]));
  if (!(normal_scale > 0.0)) return true;
  // weights: a shear row by 1 / its contact's normal force (clipped), a held wheel's moment by
  // 1 / (c_rr R^2 times it), a normal row by 1 / the largest normal force
  VectorC weight(rows);
  for (int r = 0; r < rows; ++r) {
    const auto row = static_cast<std::size_t>(r);
    const double scale = out.row_scale[row];
    weight[r] =
        out.row_axis[row] == 1
            ? 1.0 / normal_scale
            : 1.0 / (scale * std::max(out.lambda[out.row_normal[row]], 1e-6 * normal_scale));
  }
  MatrixC normal_equations = null.transpose() * weight.asDiagonal() * null;
  VectorC right = -(null.transpose() * weight.cwiseProduct(out.lambda));
  const VectorC z = normal_equations.ldlt().solve(right);
  out.lambda.noalias() += null * z;
  return true;
}

// lambda = -S^+ rhs from the last solve's null basis N, if it still spans S's null space: with
// c = max |S_ij|, S + c N N' is then positive definite and its inverse is S^+ + N N' / c. False
// (nothing written but `shifted`) when N no longer fits: S N is not 0 to kRedundantPivot, or S
// has gained a null direction (a pivot of S + c N N' at round-off). A stance's redundancy (two
// stuck points of one flat foot) lasts for as long as its mode, so this is the usual case.
bool least_norm_from_kept_null_basis(ConstrainedData& out) {
  const MatrixC& null = out.null_basis;
  if (null.rows() != out.num_rows || null.cols() == 0) return false;
  const double scale = out.schur.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return false;
  out.shifted.noalias() = out.schur * null;
  if (!(out.shifted.cwiseAbs().maxCoeff() <= kRedundantPivot * scale)) return false;
  out.shifted = out.schur;
  out.shifted.noalias() += scale * (null * null.transpose());
  out.shifted_llt.compute(out.shifted);
  if (out.shifted_llt.info() != Eigen::Success) return false;
  const auto& l = out.shifted_llt.matrixLLT();
  for (int i = 0; i < out.num_rows; ++i)
    if (!(l(i, i) * l(i, i) > kRedundantPivot * out.shifted(i, i))) return false;
  out.lambda = out.shifted_llt.solve(out.rhs);
  out.lambda.noalias() -= null * ((null.transpose() * out.rhs) / scale);
  out.lambda = -out.lambda;
  return out.lambda.allFinite();
}

// lambda = -S^+ rhs for the symmetric positive semi-definite S, its eigenvalues below
// kRedundantPivot of the largest taken as 0; the null space kept in null_basis. False when S is
// 0 (or not decomposed).
bool least_norm_symmetric(ConstrainedData& out) {
  if (least_norm_from_kept_null_basis(out)) return true;
  out.schur_eigen.compute(out.schur);
  if (out.schur_eigen.info() != Eigen::Success) return false;
  const auto& values = out.schur_eigen.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return false;
  out.null_basis = out.schur_eigen.eigenvectors().leftCols(null_dimension(out));
  VectorC coefficients = out.schur_eigen.eigenvectors().transpose() * out.rhs;
  for (int i = 0; i < out.num_rows; ++i)
    coefficients[i] =
        std::abs(values[i]) > kRedundantPivot * largest ? coefficients[i] / values[i] : 0.0;
  out.lambda.noalias() = -(out.schur_eigen.eigenvectors() * coefficients);
  return true;
}

// lambda = -S^+ rhs for a singular S that is not symmetric (a sliding contact's rows beside
// redundant stuck ones): the fully pivoted LU's particular solution (schur_full_lu, computed),
// less its part in S's null space, which S'S's eigenvectors span (left in schur_eigen for the
// split). The same as Eigen's complete orthogonal decomposition's, which allocates in its solve.
bool least_norm_general(ConstrainedData& out) {
  out.lambda = -out.schur_full_lu.solve(out.rhs);
  out.schur_eigen.compute(out.schur.transpose() * out.schur);
  if (out.schur_eigen.info() != Eigen::Success) return false;
  out.null_basis = out.schur_eigen.eigenvectors().leftCols(null_dimension(out));
  const MatrixC& null = out.null_basis;
  out.lambda -= null * (null.transpose() * out.lambda);
  return out.lambda.allFinite();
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
  out.redundant = false;
  out.minv_jt = out.mass_llt.solve(out.force_directions.transpose());
  out.schur.noalias() = out.jacobian * out.minv_jt;
  out.rhs.noalias() += out.jacobian * out.free_acceleration;
  if (out.symmetric) {
    out.schur_llt.compute(out.schur);
    bool redundant = out.schur_llt.info() != Eigen::Success;
    const auto& l = out.schur_llt.matrixLLT();
    for (int i = 0; !redundant && i < out.num_rows; ++i)
      redundant = !(l(i, i) * l(i, i) > kRedundantPivot * out.schur(i, i));
    if (!redundant) {
      out.lambda = -out.schur_llt.solve(out.rhs);
    } else {
      // statically indeterminate (more stuck rows than the motion they fix): the accelerations
      // are still unique, the forces are not; take the least-norm forces that give them, from
      // the symmetric S's eigenvectors (a pseudo-inverse that, unlike Eigen's complete
      // orthogonal decomposition, allocates nothing)
      if (!least_norm_symmetric(out)) return SolveStatus::ConstraintsSingular;
      out.redundant = true;
      if (!split_shear_by_normals(out)) return SolveStatus::ConstraintsSingular;
    }
  } else {
    out.schur_lu.compute(out.schur);
    // a sliding contact's J M^-1 W^T may be singular or change sign (Painleve): reject it,
    // unless the singular part is stuck contacts holding each other (a box on a box that slides
    // beneath it): then, as above, the least-norm forces split by the normals
    // (a redundant pair beside a wheel's rolling resistance can pass the LU's own checks with
    // a pivot at round-off, so a non-finite solve takes the redundant path too)
    bool solved = false;
    if (!may_be_singular(out.schur_lu, kRedundantPivot)) {
      out.lambda = -out.schur_lu.solve(out.rhs);
      // (a non-finite load is the model's fault, not the rows': reported as it is)
      solved = out.lambda.allFinite() || !out.rhs.allFinite();
    }
    if (!solved) {
      out.schur_full_lu.setThreshold(kRedundantPivot);
      out.schur_full_lu.compute(out.schur);
      if (out.schur_full_lu.rank() == 0) return SolveStatus::ConstraintsSingular;
      if (out.schur_full_lu.rank() == out.num_rows) {  // ill-conditioned, not redundant
        if (!(std::abs(out.schur_lu.determinant()) > 1e-300))
          return SolveStatus::ConstraintsSingular;
        out.lambda = -out.schur_lu.solve(out.rhs);
      } else {
        if (!least_norm_general(out)) return SolveStatus::ConstraintsSingular;
        out.redundant = true;
        if (!split_shear_by_normals(out)) return SolveStatus::ConstraintsSingular;
      }
    }
  }
  out.free_acceleration.noalias() += out.minv_jt * out.lambda;
  return SolveStatus::Ok;
}

constexpr int kFixedN = 8;  // up to 8 dynamic coordinates
constexpr int kFixedR = 4;  // and 0, 2 or 4 rows (one or two stuck contacts)

// the two kernels of one size: the solve of an assembled system, and assembly and solve in one
struct Kernels {
  SolveStatus (*solve)(ConstrainedData&);
  SolveStatus (*assemble_and_solve)(const StuckSystem&, ConstrainedData&);
};

template <int N, int... R>
constexpr std::array<Kernels, sizeof...(R)> kernels_for(std::integer_sequence<int, R...>) {
  return {Kernels{&solve_fixed<N, 2 * R>, &assemble_and_solve_fixed<N, 2 * R>}...};
}

template <int... N>
constexpr auto kernel_table(std::integer_sequence<int, N...>) {
  return std::array{kernels_for<N + 1>(std::make_integer_sequence<int, kFixedR / 2 + 1>())...};
}

constexpr auto kKernels = kernel_table(std::make_integer_sequence<int, kFixedN>());

}  // namespace

std::optional<SolveStatus> assemble_and_solve_stuck(const StuckSystem& in, ConstrainedData& out) {
  const auto nd = static_cast<int>(out.dynamic.size());
  const auto rows = static_cast<int>(2 * out.contacts.size());
  if (!out.dynamic_first || nd < 1 || nd > kFixedN || rows > kFixedR) return std::nullopt;
  out.num_rows = rows;
  out.symmetric = true;
  return kKernels[static_cast<std::size_t>(nd - 1)][static_cast<std::size_t>(rows / 2)]
      .assemble_and_solve(in, out);
}

SolveStatus schur_solve(ConstrainedData& out) {
  const auto n = out.mass_dd.rows();
  const int rows = out.num_rows;
  if (out.symmetric && n >= 1 && n <= kFixedN && rows <= kFixedR && rows % 2 == 0) {
    out.redundant = false;
    const SolveStatus s = kKernels[n - 1][rows / 2].solve(out);
    // redundant rows: the general solve takes the least-norm forces (the kernel left the
    // assembled inputs as they were)
    if (s != SolveStatus::ConstraintsSingular) return s;
  }
  return solve_dynamic(out);
}

}  // namespace sepdyn
