// Equilibria and linearisation in the minimal coordinates of the contact mode, against the hand-
// derived torso dynamics of case 1, the simulated settling, and the nonlinear response.

#include "sepdyn/analysis/linearization.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {
namespace {

constexpr double m1 = 50, k1 = 0.28, I1 = 3.25, g = 10, r0 = 3;

ScenarioFile example(int n, const std::vector<std::string>& sets = {}) {
  return load_scenario(
      std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case" + std::to_string(n) + ".yaml", sets);
}

TEST(Linearization, Case1EquilibriumAndEigenvaluesMatchTheTorsoAboutTheHip) {
  const ScenarioFile f = example(1);
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  // by hand: 800 th = m1 g k1 sin th + m1 (r + k1 sin th) k1 cos th
  double th = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double F =
        800 * th - m1 * g * k1 * std::sin(th) - m1 * (r0 + k1 * std::sin(th)) * k1 * std::cos(th);
    const double dF =
        800 - m1 * g * k1 * std::cos(th) - m1 * k1 * (k1 * std::cos(2 * th) - r0 * std::sin(th));
    th -= F / dF;
  }
  EXPECT_NEAR(eq.q[2], th, 1e-9);
  EXPECT_LT(eq.residual, 1e-9);
  const Linearization lin = linearize(f.scenario, eq, 0.0);
  ASSERT_EQ(lin.tangent.cols(), 1);  // 5 coordinates, 4 foot constraints
  // I_h th'' = -(800 - m1 g k1 cos th - m1 k1 (k1 cos 2th - r sin th)) dth - 80 dth'
  const double Ih = I1 + m1 * k1 * k1;
  const double stiffness =
      800 - m1 * g * k1 * std::cos(th) - m1 * k1 * (k1 * std::cos(2 * th) - r0 * std::sin(th));
  const double sigma = 80.0 / (2 * Ih), wd = std::sqrt(stiffness / Ih - sigma * sigma);
  for (Eigen::Index i = 0; i < 2; ++i) {
    EXPECT_NEAR(lin.eigenvalues[i].real(), -sigma, 1e-5 * sigma);
    EXPECT_NEAR(std::abs(lin.eigenvalues[i].imag()), wd, 1e-5 * wd);
  }
}

TEST(Linearization, PredictedSettlingMatchesTheSimulatedOne) {
  const ScenarioFile f = example(1);
  const Stability st =
      assess(linearize(f.scenario, find_equilibrium(f.scenario, 0.0), 0.0).eigenvalues);
  ASSERT_TRUE(st.stable);
  const SimulationResult r = run(f.scenario);
  const double simulated =
      settle_time(r.trajectory.series("time"), r.trajectory.series("th1"), 0.0);
  // the envelope ln(50)/sigma bounds the 2 % settling of an oscillating response from above
  EXPECT_GT(st.settling_time, simulated);
  EXPECT_LT(st.settling_time - simulated, 0.15);
}

TEST(Linearization, SingleSupportIsUnstableWithoutTheAnkleAndStableWithIt) {
  const ScenarioFile hips_only = example(3, {"controller[1].kp=0", "controller[1].kd=0"});
  const Stability unstable = assess(
      linearize(hips_only.scenario, find_equilibrium(hips_only.scenario, 0.0), 0.0).eigenvalues);
  EXPECT_FALSE(unstable.stable);
  EXPECT_GT(unstable.largest_real_part, 0.5);
  // and its simulation diverges: the stance leg tips over
  const SimulationResult r = run(hips_only.scenario);
  double tilt = 0.0;
  for (double v : r.trajectory.series("th2")) tilt = std::max(tilt, std::abs(v - std::numbers::pi));
  EXPECT_GT(tilt, 1.0);
  const ScenarioFile with_ankle = example(3);
  const Stability stable = assess(
      linearize(with_ankle.scenario, find_equilibrium(with_ankle.scenario, 0.0), 0.0).eigenvalues);
  EXPECT_TRUE(stable.stable);
}

TEST(Linearization, PredictsTheNonlinearResponseToASmallPush) {
  ScenarioFile f = example(3, {"simulation.end_time=1", "simulation.output_interval=0.1",
                               "simulation.rtol=1e-12", "simulation.atol=1e-13"});
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const Linearization lin = linearize(f.scenario, eq, 0.0);
  const Eigen::Index k = lin.tangent.cols();
  ASSERT_EQ(k, 3);  // single support: 5 coordinates, 2 constraints
  // push: a small velocity along the first minimal coordinate
  const double push = 1e-4;
  Eigen::VectorXd z0 = Eigen::VectorXd::Zero(2 * k);
  z0[k] = push;
  const auto& dyn = f.scenario.system->dynamic_coordinates();
  f.scenario.q0 = eq.q;
  f.scenario.qd0 = Eigen::VectorXd::Zero(eq.q.size());
  const Eigen::VectorXd dqd = lin.tangent * z0.tail(k);
  for (std::size_t i = 0; i < dyn.size(); ++i)
    f.scenario.qd0[dyn[i]] = dqd[static_cast<Eigen::Index>(i)];
  f.scenario.qd0[5] = 1.0;  // the platform's spin rate
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time");
    const Eigen::VectorXd z = (lin.A * t).exp() * z0;
    const Eigen::VectorXd dq = lin.tangent * z.head(k);
    for (std::size_t j = 0; j < dyn.size(); ++j) {
      const int c = dyn[j];
      const double nonlinear = tr.at(i, 1 + static_cast<std::size_t>(c)) - eq.q[c];
      worst = std::max(worst, std::abs(nonlinear - dq[static_cast<Eigen::Index>(j)]));
      largest = std::max(largest, std::abs(nonlinear));
    }
  }
  ASSERT_GT(largest, 1e-6);          // the push moved the body
  EXPECT_LT(worst, 1e-3 * largest);  // second-order small: the linearisation is the first order
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

TEST(Floquet, ForASteadyDisturbanceTheMultipliersAreTheExponentialsOfTheEigenvalues) {
  // the monodromy of an autonomous system over T is exp(A T): two formulations, one answer
  const ScenarioFile f = example(3, {"simulation.rtol=1e-12", "simulation.atol=1e-13"});
  const Linearization lin = linearize(f.scenario, find_equilibrium(f.scenario, 0.0), 0.0);
  const double T = 0.5;
  const Floquet fl = floquet(f.scenario, T, 40);
  ASSERT_EQ(fl.multipliers.size(), lin.eigenvalues.size());
  std::vector<double> expected, got;
  for (Eigen::Index i = 0; i < lin.eigenvalues.size(); ++i) {
    expected.push_back(std::abs(std::exp(lin.eigenvalues[i] * T)));
    got.push_back(std::abs(fl.multipliers[i]));
  }
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-4) << i;
  EXPECT_TRUE(fl.stable);
}

TEST(Floquet, Case4IsStableOnItsPeriodicResponse) {
  const ScenarioFile f = example(4, {"simulation.rtol=1e-11", "simulation.atol=1e-12"});
  const Floquet fl = floquet(f.scenario, 2.0, 5);
  EXPECT_TRUE(fl.stable);
  double largest = 0.0;
  for (Eigen::Index i = 0; i < fl.multipliers.size(); ++i)
    largest = std::max(largest, std::abs(fl.multipliers[i]));
  EXPECT_LT(largest, 1.0);
  EXPECT_GT(largest, 1e-4);  // measurable: the slow modes decay by e^-2.6 or so per period
}

}  // namespace
}  // namespace sepdyn
