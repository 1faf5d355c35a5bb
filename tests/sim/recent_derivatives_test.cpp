// The integrators' memory of their last right-hand sides (src/sim/integrators.hpp): an entry is
// found only for exactly its (t, x), gives back its derivative and event values, and the oldest
// of more than four is forgotten. The point an event check evaluated (without the account's
// rates) serves a right-hand side there, rates added, as a whole evaluation would.

#include <cmath>

#include "integrators.hpp"
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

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

TEST(RhsContext, AnEventCheckThenARightHandSideAtOnePointIsOneWholeEvaluation) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml");
  const System& system = *file.scenario.system;
  ASSERT_GE(system.account_offset(), 0);
  Eigen::VectorXd x = system.make_state(file.scenario.q0, file.scenario.qd0);
  x[2] += 0.01;  // th1 off the start: the hip drives, the account's rates are not zero
  x[7] = 0.3;    // th1d
  RhsContext context(system, false, nullptr);
  Workspace ws = system.make_workspace();
  Eigen::VectorXd whole(x.size()), g(system.num_events()), xdot(x.size());
  ASSERT_TRUE(system.derivative(0.5, x.data(), whole.data(), ws));
  ASSERT_EQ(evaluate_events(context, 0.5, x.data(), g.data()), 0);
  EXPECT_EQ(context.workspace.evaluations, 1);
  ASSERT_EQ(evaluate_rhs(context, 0.5, x.data(), xdot.data()), 0);
  EXPECT_EQ(context.workspace.evaluations, 1);  // the same point: not evaluated again
  for (int i = 0; i < x.size(); ++i) EXPECT_EQ(xdot[i], whole[i]) << i;
  EXPECT_NE(whole.tail(kAccountEntries).norm(), 0.0);
}

}  // namespace
}  // namespace sepdyn::detail
