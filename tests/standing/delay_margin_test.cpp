// Stability under delayed feedback against the delayed inverted pendulum's closed form
// (docs/senses.md): J thdd = m g h th - KP th(t - tau) - KD thd(t - tau) has the characteristic
// function J s^2 - m g h + (KP + KD s) e^{-s tau}. At a crossing s = i w its modulus gives
//   J^2 w^4 + (2 J m g h - KD^2) w^2 + (m g h)^2 - KP^2 = 0
// and its phase w tau = atan2(KD w, KP); and no gains stabilise it beyond sqrt(2 J / (m g h)).

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/analysis/delay_stability.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kMass = 75.0, kHeight = 0.83, kJ = 66.0, kG = 9.81;
constexpr double kKp = 943.9, kKd = 313.5;
constexpr double kMgh = kMass * kG * kHeight;
const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/delayed-pendulum.yaml";

DelayedSystem pendulum(double kp, double kd, double tau) {
  DelayedSystem d;
  d.A0 = Eigen::Matrix2d{{0.0, 1.0}, {kMgh / kJ, 0.0}};
  d.delays = {tau};
  d.A = {Eigen::Matrix2d{{0.0, 0.0}, {-kp / kJ, -kd / kJ}}};
  return d;
}

struct Crossing {
  double frequency, delay;
};

Crossing closed_form(double kp, double kd) {
  const double a = kJ * kJ, b = 2 * kJ * kMgh - kd * kd, c = kMgh * kMgh - kp * kp;
  const double w = std::sqrt((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  return {w, std::atan2(kd * w, kp) / w};
}

TEST(DelayMargin, MatchesTheClosedForm) {
  const Crossing expected = closed_form(kKp, kKd);
  EXPECT_NEAR(expected.delay, 0.2422, 5e-4);  // the figure the example's comment quotes
  const DelayMargin m = delay_margin(pendulum(kKp, kKd, 0.2), 5.0);
  ASSERT_TRUE(m.stable_without_delay);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.delay, expected.delay, 1e-8);
  EXPECT_NEAR(m.frequency, expected.frequency, 1e-6);
}

TEST(DelayMargin, RootsSolveTheCharacteristicEquation) {
  for (double tau : {0.05, 0.2, 0.3}) {
    const Eigen::VectorXcd roots = characteristic_roots(pendulum(kKp, kKd, tau), 6);
    ASSERT_GE(roots.size(), 2) << tau;
    for (Eigen::Index i = 0; i < roots.size(); ++i) {
      const std::complex<double> s = roots[i];
      const std::complex<double> f = kJ * s * s - kMgh + (kKp + kKd * s) * std::exp(-s * tau);
      EXPECT_LT(std::abs(f), 1e-8 * (kJ * std::norm(s) + kKp)) << tau << " " << s;
    }
    // rightmost first
    for (Eigen::Index i = 1; i < roots.size(); ++i)
      EXPECT_GE(roots[i - 1].real(), roots[i].real() - 1e-12);
  }
}

// a delay of zero is the plain PD: the quadratic's roots
TEST(DelayMargin, WithoutDelayTheRootsAreTheQuadratics) {
  const Eigen::VectorXcd roots = characteristic_roots(pendulum(kKp, kKd, 0.2).scaled(0.0), 2);
  const std::complex<double> disc = kKd * kKd - 4.0 * kJ * (kKp - kMgh);
  const std::complex<double> root = (-kKd + std::sqrt(disc)) / (2.0 * kJ);
  EXPECT_NEAR(std::abs(roots[0] - root) * std::abs(roots[0] - std::conj(root)), 0.0, 1e-9);
}

// no PD gains stabilise beyond sqrt(2 J / (m g h)); below it some do
TEST(DelayMargin, NoGainsStabiliseBeyondTheBound) {
  const double bound = std::sqrt(2 * kJ / kMgh);
  EXPECT_NEAR(bound, 0.4649, 1e-4);
  auto stable_gains = [](double tau) {
    int stable = 0;
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; j <= 20; ++j) {
        const double kp = kMgh * (1.0 + 0.5 * i / 20.0), kd = 2.0 * kMgh * tau * j / 20.0;
        if (characteristic_roots(pendulum(kp, kd, tau), 2)[0].real() < 0.0) ++stable;
      }
    }
    return stable;
  };
  EXPECT_EQ(stable_gains(1.02 * bound), 0);
  EXPECT_GT(stable_gains(0.9 * bound), 0);
}

// the scenario's linearisation splits into the present and delayed parts of the closed form
TEST(DelayMargin, TheScenarioLinearisationHasTheDelayedParts) {
  const Scenario s = load_scenario(kFile, {}).scenario;
  const Linearization lin = linearize(s, find_equilibrium(s, 0.0), 0.0);
  const DelayedSystem expected = pendulum(kKp, kKd, 0.2);
  ASSERT_EQ(lin.delays, std::vector<double>{0.2});
  EXPECT_LT((lin.A_present - expected.A0).norm(), 1e-6);
  ASSERT_EQ(lin.A_delayed.size(), 1u);
  EXPECT_LT((lin.A_delayed[0] - expected.A[0]).norm(), 1e-6);
  EXPECT_LT((lin.A_present + lin.A_delayed[0] - lin.A).norm(), 1e-6);
  // its eigenvalues are the delayed equation's rightmost roots
  const Eigen::VectorXcd roots = characteristic_roots(expected, 2);
  EXPECT_LT(std::abs(lin.eigenvalues[0] - roots[0]), 1e-6);
}

}  // namespace
}  // namespace sepdyn
