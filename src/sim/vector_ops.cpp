// The serial vector's hot operations, compiled with sepdyn's optimisation (see vector_ops.hpp).

#include "vector_ops.hpp"

#include <cmath>

#include <Eigen/Core>

namespace sepdyn::detail {
namespace {

using Map = Eigen::Map<Eigen::VectorXd>;

Map data(N_Vector v) {
  return {NV_DATA_S(v), NV_LENGTH_S(v)};
}

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  data(z) = a * data(x) + b * data(y);  // coefficient-wise: z may be x or y
}

void scale(double c, N_Vector x, N_Vector z) {
  data(z) = c * data(x);
}

// the error weights, 1 / (rtol |y| + atol), each step
void absolute(N_Vector x, N_Vector z) {
  data(z) = data(x).cwiseAbs();
}
void inverse(N_Vector x, N_Vector z) {
  data(z) = data(x).cwiseInverse();
}
void add_constant(N_Vector x, double b, N_Vector z) {
  data(z) = data(x).array() + b;
}

double weighted_square_sum(N_Vector x, N_Vector w) {
  return data(x).cwiseProduct(data(w)).squaredNorm();
}

double weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}

// z = sum c_i X_i. The solvers update in place (z is one of the X_i, so far always X_0): the
// terms in z are applied first, as one scaling, and the others added after. Out of place, a term
// with coefficient 1 is taken first, then the others in order: ERKStep forms its last stage as
// y_n + h sum a_sj F_j and the step's solution as h sum b_j F_j + y_n, and with a last row
// a_s = b (first same as last) this makes the two equal to the bit, so the event functions at
// the step's end find the stage's evaluation and are not evaluated again.
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  Map zd = data(z);
  bool in_place = false;
  double c_z = 0.0;
  for (int i = 0; i < nvec; ++i) {
    if (NV_DATA_S(X[i]) == zd.data()) {
      in_place = true;
      c_z += c[i];
    }
  }
  int first = -1;  // the term already in z
  if (in_place) {
    if (c_z != 1.0) zd *= c_z;
  } else {
    first = 0;
    for (int i = 0; i < nvec; ++i) {
      if (c[i] == 1.0) {
        first = i;
        break;
      }
    }
    zd = c[first] * data(X[first]);
  }
  for (int i = 0; i < nvec; ++i) {
    if (i != first && NV_DATA_S(X[i]) != zd.data()) zd += c[i] * data(X[i]);
  }
  return 0;
}

// Z_i = a_i x + Y_i (Z_i may be Y_i)
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const Map xd = data(x);
  for (int i = 0; i < nvec; ++i) data(Z[i]) = a[i] * xd + data(Y[i]);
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
}

}  // namespace sepdyn::detail
