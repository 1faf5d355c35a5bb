// The serial vector's hot operations, compiled with sepdyn's optimisation (see vector_ops.hpp).

#include "vector_ops.hpp"

#include <cmath>
#include <utility>

namespace sepdyn::detail {
namespace {

// Plain loops over the raw arrays: at the solvers' sizes (10 for the biped) an Eigen map's
// set-up (alignment peeling, tails) cost as much as the arithmetic (80 instructions for a
// linear sum of 10, 630 for a linear combination of 13). z may be x or y: element-wise.
double* data(N_Vector v) {
  return NV_DATA_S(v);
}
sunindextype size(N_Vector v) {
  return NV_LENGTH_S(v);
}

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = c * xd[i];
}

// the error weights, 1 / (rtol |y| + atol), each step
void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}
void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = xd[i] + b;
}

double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double sum = 0.0;
  for (sunindextype i = 0, n = size(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(size(x)));
}

// z[k] = scale base[k] + c_0 x_0[k] + ... + c_{m-1} x_{m-1}[k] over n elements, the terms added
// in order, in one pass (z is none of the x_i; it may be base: each element is read before it
// is written)
struct Terms {
  sunindextype n;
  double scale;
  const double* base;
  int m;
  const double* const* x;
  const double* c;
  double* z;
};

// M >= 0 fixes m at compile time, so that the inner sum unrolls
template <int M>
void sum_terms(const Terms& t) {
  const int m = M >= 0 ? M : t.m;
  for (sunindextype k = 0; k < t.n; ++k) {
    double v = t.scale * t.base[k];
#pragma GCC unroll 8
    for (int i = 0; i < m; ++i) v += t.c[i] * t.x[i][k];
    t.z[k] = v;
  }
}

// the kernel for m terms: unrolled for m <= kUnrolledTerms
constexpr int kUnrolledTerms = 8;
template <int... M>
void sum_terms_fixed(const Terms& t, std::integer_sequence<int, M...>) {
  const bool fixed = ((t.m == M ? (sum_terms<M>(t), true) : false) || ...);
  if (!fixed) sum_terms<-1>(t);
}

// z = sum c_i X_i. The solvers update in place (z is one of the X_i, so far always X_0): the
// terms in z are applied first, as one scaling, and the others added after. Out of place, a term
// with coefficient 1 is taken first, then the others in order: ERKStep forms its last stage as
// y_n + h sum a_sj F_j and the step's solution as h sum b_j F_j + y_n, and with a last row
// a_s = b (first same as last) this makes the two equal to the bit, so the event functions at
// the step's end find the stage's evaluation and are not evaluated again. Each element sees the
// operations in that order, in one pass (CVODE's interpolation at each sample sums 6 vectors).
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  constexpr int kMaxTerms = 16;  // beyond: the scaling and the terms pass by pass
  double* zd = data(z);
  const sunindextype n = size(z);
  bool in_place = false;
  double c_z = 0.0;
  for (int i = 0; i < nvec; ++i) {
    if (data(X[i]) == zd) {
      in_place = true;
      c_z += c[i];
    }
  }
  int first = -1;  // the term already in z
  if (!in_place) {
    first = 0;
    for (int i = 0; i < nvec; ++i) {
      if (c[i] == 1.0) {
        first = i;
        break;
      }
    }
  }
  const double* base = in_place ? zd : data(X[first]);
  const double scale = in_place ? c_z : c[first];
  if (nvec <= kMaxTerms) {
    const double* terms[kMaxTerms];
    double coefficients[kMaxTerms];
    int m = 0;
    for (int i = 0; i < nvec; ++i) {
      if (i == first || data(X[i]) == zd) continue;
      terms[m] = data(X[i]);
      coefficients[m++] = c[i];
    }
    sum_terms_fixed({n, scale, base, m, terms, coefficients, zd},
                    std::make_integer_sequence<int, kUnrolledTerms + 1>());
    return 0;
  }
  if (!in_place || c_z != 1.0) {
    for (sunindextype k = 0; k < n; ++k) zd[k] = scale * base[k];
  }
  for (int i = 0; i < nvec; ++i) {
    const double* xd = data(X[i]);
    if (i == first || xd == zd) continue;
    const double ci = c[i];
    for (sunindextype k = 0; k < n; ++k) zd[k] += ci * xd[k];
  }
  return 0;
}

// Z_i = a_i x + Y_i (Z_i may be Y_i)
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  const sunindextype n = size(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = data(Y[i]);
    double* zd = data(Z[i]);
    const double ai = a[i];
    for (sunindextype k = 0; k < n; ++k) zd[k] = ai * xd[k] + yd[k];
  }
  return 0;
}

// z = c (CVODE's root finding and history set-up clear vectors each step)
void set_constant(double c, N_Vector z) {
  double* zd = data(z);
  for (sunindextype i = 0, n = size(z); i < n; ++i) zd[i] = c;
}

// Z_i = c_i X_i (Z_i may be X_i): CVODE rescales its history array when the step changes
int scale_vector_array(int nvec, double* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) {
    const double* xd = data(X[j]);
    double* zd = data(Z[j]);
    const double cj = c[j];
    for (sunindextype i = 0, n = size(Z[j]); i < n; ++i) zd[i] = cj * xd[i];
  }
  return 0;
}

}  // namespace

void use_compiled_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvwrmsnorm = weighted_rms_norm;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvconst = set_constant;
  ops->nvscalevectorarray = scale_vector_array;
}

}  // namespace sepdyn::detail
