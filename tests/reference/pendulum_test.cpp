// Closed-form oracles for pendulums: the exact period (complete elliptic integral) and the
// equilibrium angle of a pendulum hanging from a spinning platform.

#include <cmath>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/control/controller.hpp"
#include "sepdyn/model/motion_profile.hpp"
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
                                           PeriodCase{IntegratorKind::ArkodeErk, 0.35},
                                           PeriodCase{IntegratorKind::OdeintDopri5, 0.0},
                                           PeriodCase{IntegratorKind::OdeintDopri5, 0.35}));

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

TEST(PlannedReference, ThePdTracksAPlanWithTheErrorOfItsForcedOscillator) {
  // No gravity; u = -kp (th - r) - kd (thd - rd) with r = a sin(w t): the error e = th - r obeys
  // J e'' + kd e' + kp e = -J r'' = J a w^2 sin(w t), whose steady amplitude is
  // J a w^2 / sqrt((kp - J w^2)^2 + (kd w)^2). Without the plan's rate in the damping term it
  // would be a w sqrt(J^2 w^2 + kd^2) / sqrt(...) instead.
  const double m = 1.7, l = 1.3, I = 0.2, kp = 100.0, kd = 20.0, a = 0.3, w = 2.0;
  const Model model = test::pendulum(m, l, I, 0.0);
  const double J = I + m * l * l;
  Eigen::MatrixXd Kp = Eigen::MatrixXd::Zero(1, model.num_coordinates()), Kd = Kp;
  Kp(0, 0) = kp;
  Kd(0, 0) = kd;
  auto pd = std::make_unique<LinearFeedback>(
      model, Kp, Kd, Eigen::VectorXd::Zero(model.num_coordinates()), Eigen::VectorXd::Zero(1));
  pd->plan(0, MotionProfile::sine(a, w));
  System system(model, {}, std::move(pd));
  SimulationOptions o;
  o.end_time = 30.0;
  o.output_interval = 0.01;
  o.integrator.relative_tolerance = 1e-11;
  o.integrator.absolute_tolerance = 1e-12;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates()), qd = q;
  qd[0] = a * w;  // on the plan at the start
  const SimulationResult r = simulate(system, system.make_state(q, qd), o);
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  double largest = 0.0;  // over the last 10 s, long after the transient (decay kd / 2J per s)
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time");
    if (t < 20.0) continue;
    largest = std::max(largest, std::abs(tr.at(i, "th") - a * std::sin(w * t)));
  }
  const double amplitude = J * a * w * w / std::hypot(kp - J * w * w, kd * w);
  EXPECT_NEAR(largest, amplitude, 2e-4 * amplitude);  // 0.01 s samples of a 3 s period
}

}  // namespace
}  // namespace sepdyn
