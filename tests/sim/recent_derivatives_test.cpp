// The integrators' memory of their last right-hand sides (src/sim/integrators.hpp): an entry is
// found only for exactly its (t, x), gives back its derivative and event values, and the oldest
// of more than four is forgotten.

#include <cmath>

#include "integrators.hpp"
#include <gtest/gtest.h>

namespace sepdyn::detail {
namespace {

TEST(RecentDerivatives, HoldsTheLastFourPointsExactly) {
  RecentDerivatives recent(3, 2);
  auto point = [](int i) { return Eigen::Vector3d(0.1 * i, -1.0, 2.0 + i); };
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d x = point(i), xdot = 10.0 * x;
    const Eigen::Vector2d g(i, -i);
    recent.insert(0.5 * i, x.data(), xdot.data(), g.data());
  }
  EXPECT_EQ(recent.find(0.0, point(0).data()), -1);  // the oldest, forgotten
  for (int i = 1; i < 5; ++i) {
    const int k = recent.find(0.5 * i, point(i).data());
    ASSERT_GE(k, 0) << i;
    EXPECT_EQ(Eigen::Map<const Eigen::Vector3d>(recent.derivative(k)), 10.0 * point(i));
    EXPECT_EQ(recent.events(k)[0], i);
    EXPECT_EQ(recent.events(k)[1], -i);
  }
  // one bit off in x, or in t: not the point
  Eigen::Vector3d x = point(3);
  x[1] = std::nextafter(x[1], 0.0);
  EXPECT_EQ(recent.find(1.5, x.data()), -1);
  EXPECT_EQ(recent.find(std::nextafter(1.5, 2.0), point(3).data()), -1);
  recent.clear();
  EXPECT_EQ(recent.find(2.0, point(4).data()), -1);
}

}  // namespace
}  // namespace sepdyn::detail
