// Closed-form oracles for pendulums: the exact period (complete elliptic integral) and the
// equilibrium angle of a pendulum hanging from a spinning platform.

#include <cmath>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/control/controller.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {
namespace {

struct PeriodCase {
  IntegratorKind kind;
  double inertia;
};

class PendulumPeriod : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(PendulumPeriod, MatchesTheEllipticIntegral) {
  // T = 4 sqrt(I_O / (m g l)) K(sin(theta0 / 2)), I_O = I + m l^2 the inertia about the pivot
  const double m = 1.7, l = 1.3, g = 9.81, theta0 = 1.0, I = GetParam().inertia;
  System system(test::pendulum(m, l, I, g), {}, nullptr);
  const double I_O = I + m * l * l;
  const double period =
      4.0 * std::sqrt(I_O / (m * g * l)) * std::comp_ellint_1(std::sin(theta0 / 2));
  SimulationOptions o;
  o.end_time = period;
  o.output_interval = period / 4.0;
  o.integrator.kind = GetParam().kind;
  o.integrator.relative_tolerance = 1e-13;
  o.integrator.absolute_tolerance = 1e-14;
  Eigen::VectorXd q(1), qd = Eigen::VectorXd::Zero(1);
  q << theta0;
  const SimulationResult r = simulate(system, system.make_state(q, qd), o);
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  // back at the turning point after one period: thd(T) = 0; a period error dT would leave
  // thd(T) = thdd(theta0) dT
  const double thdd0 = -m * g * l * std::sin(theta0) / I_O;
  const double period_error = tr.at(last, "thd") / thdd0;
  EXPECT_LT(std::abs(period_error) / period, 1e-8);
  EXPECT_NEAR(tr.at(last, "th"), theta0, 1e-8);
  // and at the other turning point after half a period
  EXPECT_NEAR(tr.at(2, "th"), -theta0, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Integrators,
                         PendulumPeriod,
                         ::testing::Values(PeriodCase{IntegratorKind::ArkodeErk, 0.0},
                                           PeriodCase{IntegratorKind::CvodeAdams, 0.0},
                                           PeriodCase{IntegratorKind::ArkodeErk, 0.35}));

TEST(SpinningPendulum, SettlesAtTheClosedFormAngle) {
  // in the spinning plane the effective potential -m g l cos th - 1/2 w^2 m (R + l sin th)^2 is
  // stationary where tan th = w^2 (R + l sin th) / g; solve that by Newton
  const double m = 2.0, l = 0.8, I = 0.1, g = 9.81, R = 1.5, w = 2.0;
  double th = 0.5;
  for (int i = 0; i < 50; ++i) {
    const double f = g * std::sin(th) - w * w * (R + l * std::sin(th)) * std::cos(th);
    const double df = g * std::cos(th) - w * w * (l * std::cos(2 * th) - R * std::sin(th));
    th -= f / df;
  }
  const Model model = test::pendulum(m, l, I, g, {0.0, 0.0}, R, w);
  // a pure damper at the pivot (u = -c thd) removes energy without moving the equilibrium
  Eigen::MatrixXd kp = Eigen::MatrixXd::Zero(1, 2), kd = Eigen::MatrixXd::Zero(1, 2);
  kd(0, 0) = 3.0;
  auto damper = std::make_unique<LinearFeedback>(model, kp, kd, Eigen::VectorXd::Zero(2),
                                                 Eigen::VectorXd::Zero(1));
  System system(model, {}, std::move(damper));
  SimulationOptions o;
  o.end_time = 40.0;
  o.output_interval = 1.0;
  o.integrator.relative_tolerance = 1e-11;
  o.integrator.absolute_tolerance = 1e-12;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2), qd = Eigen::VectorXd::Zero(2);
  const SimulationResult r = simulate(system, system.make_state(q, qd), o);
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  ASSERT_GT(th, 0.3);  // an outward lean well away from hanging straight
  EXPECT_NEAR(tr.at(tr.num_rows() - 1, "th"), th, 1e-8);
}

}  // namespace
}  // namespace sepdyn
