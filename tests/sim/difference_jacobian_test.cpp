// The unit-scaled difference-quotient Jacobian (src/sim/difference_jacobian.hpp) on paper case 1
// at rest, where its rates are of round-off size: each column against a central difference
// with a step of 1e-5 in the state's units; the position rows' rate columns exactly the
// identity; the work-energy account's columns exactly zero; the state restored; and no heap
// allocation. And BDF with it through a quiet stretch into a platform's ramp: the run lands on
// the ramp's breakpoints and agrees with CVODE's own Jacobian at every sample. And, as the
// default, its accuracy on a still stance against an independent tight reference.

#include "difference_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/alloc_counter.hpp"
#include <gtest/gtest.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn::detail {
namespace {

TEST(DifferenceJacobian, MatchesCentralDifferencesAtRest) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml");
  const System& system = *file.scenario.system;
  Eigen::VectorXd x = file.scenario.initial_state();
  const Eigen::Index n = x.size();
  const int dynamic = static_cast<int>(system.dynamic_coordinates().size());
  ASSERT_GE(system.account_offset(), 2 * dynamic);  // the account is there to be left out
  for (int k = 0; k < dynamic; ++k) x[dynamic + k] = 1e-13 * (k + 1);  // rates of round-off
  const double t = 2.0;

  RhsContext context(system, false, nullptr);
  Eigen::VectorXd fx(n);
  ASSERT_EQ(evaluate_rhs(context, t, x.data(), fx.data()), 0);
  SUNContext sun = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &sun), 0);
  SUNMatrix J = SUNDenseMatrix(n, n, sun);
  // every entry is written (the caller keeps J without clearing it first)
  std::fill_n(SUNDenseMatrix_Data(J), n * n, std::numeric_limits<double>::quiet_NaN());
  const Eigen::VectorXd x_before = x;
  long during = -1;
  {
    const test::AllocationCounter counter;
    ASSERT_EQ(difference_jacobian(context, t, x.data(), fx.data(), J), 0);
    during = counter.count();
  }
  EXPECT_EQ(during, 0);
  EXPECT_EQ(x, x_before);
  const Eigen::Map<const Eigen::MatrixXd> ours(SUNDenseMatrix_Data(J), n, n);
  EXPECT_TRUE(ours.allFinite());  // no entry left as it was

  // central differences, O(h^2) = 1e-10 truncation, round-off 1e-15 / 1e-5 = 1e-10
  constexpr double h = 1e-5;
  Eigen::MatrixXd central(n, n);
  Eigen::VectorXd plus(n), minus(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x_before, xm = x_before;
    xp[j] += h;
    xm[j] -= h;
    ASSERT_EQ(evaluate_rhs(context, t, xp.data(), plus.data()), 0);
    ASSERT_EQ(evaluate_rhs(context, t, xm.data(), minus.data()), 0);
    central.col(j) = (plus - minus) / (2.0 * h);
  }
  const int fed_back = system.account_offset();
  for (Eigen::Index j = 0; j < fed_back; ++j) {
    const double scale = 1.0 + central.col(j).cwiseAbs().maxCoeff();
    // forward differences of step 1.5e-8: truncation about 1e-8 of the second derivatives
    EXPECT_LT((ours.col(j) - central.col(j)).cwiseAbs().maxCoeff(), 1e-6 * scale) << "column " << j;
  }
  for (int k = 0; k < dynamic; ++k) {
    for (int i = 0; i < dynamic; ++i)  // q' = qd, exactly
      EXPECT_EQ(ours(i, dynamic + k), i == k ? 1.0 : 0.0) << i << ", " << k;
  }
  for (Eigen::Index j = fed_back; j < n; ++j) EXPECT_EQ(ours.col(j).cwiseAbs().maxCoeff(), 0.0);

  SUNMatDestroy(J);
  SUNContext_Free(&sun);
}

// The hip strategy stands still for 0.5 s, then its platform translates 2 cm in 0.5 s. Without
// landing on the ramp's breakpoints, BDF with an accurate Jacobian took one step over the whole
// ramp: the body never moved and the energy balance was 0.2 J off.
TEST(DifferenceJacobian, BdfLandsOnARampAfterAQuietStretch) {
  const std::string path = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/strategy-hip.yaml";
  const ScenarioFile unit = load_scenario(path, {"simulation.jacobian=unit-scaled"});
  const ScenarioFile cvode = load_scenario(path, {"simulation.jacobian=cvode"});
  const SimulationResult a = run(unit.scenario), b = run(cvode.scenario);
  ASSERT_TRUE(a.completed) << a.error;
  ASSERT_TRUE(b.completed) << b.error;
  ASSERT_EQ(a.trajectory.num_rows(), b.trajectory.num_rows());
  double sway = 0.0;
  for (std::size_t i = 0; i < a.trajectory.num_rows(); ++i) {
    for (const char* c : {"ankle", "knee", "hip"})  // tolerances 1e-8 relative, 1e-10 absolute
      EXPECT_NEAR(a.trajectory.at(i, c), b.trajectory.at(i, c), 2e-6) << c << " at row " << i;
    EXPECT_LT(std::abs(a.trajectory.at(i, "energy_residual")), 1e-5);
    sway = std::max(sway, std::abs(a.trajectory.at(i, "ankle") - a.trajectory.at(0, "ankle")));
  }
  EXPECT_GT(sway, 0.1);  // the ankle swings through 0.15 rad
}

// The default. On the deck that tips a person onto the toes (8 s at rest but for a slow tilt),
// BDF with the default Jacobian follows a tight reference (ARKODE Verner at rtol 1e-11, an
// independent method) to 2e-5 of each column's range at every sample. With CVODE's own the
// ankle's rate, a round-off-sized velocity, was 1.8e-4 of its range off.
TEST(DifferenceJacobian, IsTheDefaultAndFollowsATightReferenceOnAStillStance) {
  const std::string path = std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/tipping.yaml";
  const ScenarioFile file = load_scenario(path);
  ASSERT_EQ(file.scenario.simulation.integrator.kind, IntegratorKind::CvodeBdf);
  EXPECT_EQ(file.scenario.simulation.integrator.jacobian, BdfJacobian::UnitScaled);
  const ScenarioFile tight = load_scenario(
      path, {"simulation.integrator=arkode-erk", "simulation.rtol=1e-11", "simulation.atol=1e-13"});
  const SimulationResult r = run(file.scenario), reference = run(tight.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_TRUE(reference.completed) << reference.error;
  ASSERT_EQ(r.trajectory.num_rows(), reference.trajectory.num_rows());
  for (const char* c : {"ankle", "ankled", "thf", "thfd", "toe.normal", "heel.normal"}) {
    double low = INFINITY, high = -INFINITY, worst = 0.0;
    for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i) {
      const double v = reference.trajectory.at(i, c);
      low = std::min(low, v);
      high = std::max(high, v);
      worst = std::max(worst, std::abs(r.trajectory.at(i, c) - v));
    }
    ASSERT_GT(high - low, 0.0) << c;
    EXPECT_LT(worst, 2e-5 * (high - low)) << c;
  }
}

}  // namespace
}  // namespace sepdyn::detail
