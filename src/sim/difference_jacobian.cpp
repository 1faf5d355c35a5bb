#include "difference_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <sunmatrix/sunmatrix_dense.h>

namespace sepdyn::detail {

int difference_jacobian(RhsContext& context, double t, double* x, const double* fx, SUNMatrix J) {
  const long n = SUNDenseMatrix_Columns(J);
  const int account = context.system.account_offset();
  const long fed_back = account >= 0 ? account : n;  // the columns that change f
  const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  for (long j = 0; j < n; ++j) {
    double* column = SUNDenseMatrix_Column(J, j);
    if (j >= fed_back) {
      std::fill_n(column, n, 0.0);
      continue;
    }
    const double saved = x[j];
    x[j] = saved + root_eps * std::max(std::abs(saved), 1.0);
    const double increment = x[j] - saved;  // the step as represented, not as asked for
    const int flag = evaluate_rhs(context, t, x, column);
    x[j] = saved;
    if (flag != 0) return flag;
    for (long i = 0; i < n; ++i) column[i] = (column[i] - fx[i]) / increment;
  }
  return 0;
}

}  // namespace sepdyn::detail
