#pragma once
// Private: the hot algorithms as templates on the number of coordinates N. The workspace's
// matrices have fixed capacity and a run-time size; for the small models sepdyn is built for
// (N <= 8) the same storage is viewed at a compile-time size, so Eigen unrolls and vectorises
// the 2 x N Jacobian arithmetic instead of looping over run-time bounds. Larger models take
// the Eigen::Dynamic instance of the same code.

#include <type_traits>

#include <Eigen/Core>

#include "sepdyn/common/types.hpp"

namespace sepdyn::detail {

/// Largest coordinate count with its own compile-time instance.
inline constexpr int kMaxFixedCoordinates = 8;

template <int N>
using Size = std::integral_constant<int, N>;

/// Calls f(Size<n>{}) for 1 <= n <= kMaxFixedCoordinates, else f(Size<Eigen::Dynamic>{}).
template <typename F>
decltype(auto) with_size(int n, F&& f) {
  switch (n) {
    case 1:
      return f(Size<1>{});
    case 2:
      return f(Size<2>{});
    case 3:
      return f(Size<3>{});
    case 4:
      return f(Size<4>{});
    case 5:
      return f(Size<5>{});
    case 6:
      return f(Size<6>{});
    case 7:
      return f(Size<7>{});
    case 8:
      return f(Size<8>{});
    default:
      return f(Size<Eigen::Dynamic>{});
  }
}

/// A 2 x n Jacobian (n = its current column count) viewed as 2 x N.
template <int N>
Eigen::Map<Eigen::Matrix<double, 2, N>> view(Matrix2N& m) {
  return {m.data(), 2, m.cols()};
}
template <int N>
Eigen::Map<const Eigen::Matrix<double, 2, N>> view(const Matrix2N& m) {
  return {m.data(), 2, m.cols()};
}
/// A vector of dim n viewed as dim N.
template <int N>
Eigen::Map<const Eigen::Matrix<double, N, 1>> view(const double* v, int n) {
  return {v, n};
}
}  // namespace sepdyn::detail
