#pragma once
// Fourth-order central differences: truncation O(h^4), so a step of 1e-3..1e-4 leaves both
// truncation and round-off far below the tolerances the tests use.

#include <type_traits>

#include <Eigen/Core>

namespace sepdyn::test {

/// d/ds f(s) at s = 0; f returns a double or a plain Eigen object (evaluated, never an
/// expression, so no temporary is left dangling).
template <typename F>
auto derivative(const F& f, double h) {
  using T = std::decay_t<decltype(f(0.0))>;
  const T a = f(2.0 * h), b = f(h), c = f(-h), d = f(-2.0 * h);
  return T((8.0 * (b - c) - (a - d)) / (12.0 * h));
}

}  // namespace sepdyn::test
