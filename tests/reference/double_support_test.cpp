// Paper case 1 (double support, betad = 1) against its static equilibrium solved by hand:
// with the feet pinned the hip is fixed, and the torso balances the hip PD torque against the
// gravity and centrifugal moments about the hip.

#include <cmath>
#include <numbers>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

double cross(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Equilibrium {
  Eigen::VectorXd q;
  double th1;
};

// 2 kp th1 = m1 g k1 sin th1 + m1 w^2 (r + k1 sin th1) k1 cos th1, by Newton
Equilibrium case1_equilibrium(const PaperBipedParameters& p, double w, double kp) {
  double th = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double s = std::sin(th), c = std::cos(th);
    const double f =
        2 * kp * th - p.m1 * p.g * p.k1 * s - p.m1 * w * w * (p.r + p.k1 * s) * p.k1 * c;
    const double df = 2 * kp - p.m1 * p.g * p.k1 * c -
                      p.m1 * w * w * p.k1 * (p.k1 * c * c - (p.r + p.k1 * s) * s);
    th -= f / df;
  }
  return {paper_double_support_pose(p, std::sin(std::numbers::pi / 4), th), th};
}

TEST(DoubleSupport, ForcesAtTheEquilibriumBalanceGravityAndCentrifugalForce) {
  const PaperBipedParameters p;
  const double w = 1.0, half = std::sin(std::numbers::pi / 4);
  const Equilibrium eq = case1_equilibrium(p, w, 400.0);
  Scenario s = paper_double_support_case(1, p);
  Workspace ws = s.system->make_workspace();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  qd[5] = w;
  const Eigen::VectorXd x = s.system->make_state(eq.q, qd);
  Eigen::VectorXd xdot(x.size());
  ASSERT_TRUE(s.system->derivative(0.0, x.data(), xdot.data(), ws));
  // it is an equilibrium: no acceleration
  EXPECT_LT(xdot.tail(5).cwiseAbs().maxCoeff(), 1e-9);
  // external forces on the body, by hand: weight and centrifugal force at each centre of mass
  const double th1 = eq.th1, th2 = eq.q[3], th3 = eq.q[4];
  const Vector2 hip(0.0, std::cos(std::numbers::pi / 4));
  const Vector2 com[3] = {hip + p.k1 * Vector2(std::sin(th1), std::cos(th1)),
                          hip + p.k2 * Vector2(std::sin(th2), std::cos(th2)),
                          hip + p.k3 * Vector2(std::sin(th3), std::cos(th3))};
  const double mass[3] = {p.m1, p.m2, p.m3};
  Vector2 external = Vector2::Zero();
  double external_moment = 0.0;  // about the hip
  for (int b = 0; b < 3; ++b) {
    const Vector2 f(mass[b] * w * w * (p.r + com[b].x()), -mass[b] * p.g);
    external += f;
    external_moment += cross(com[b] - hip, f);
  }
  const Vector2 F2 = ws.constrained.contact_force[0], F3 = ws.constrained.contact_force[1];
  const Vector2 sum = F2 + F3;
  const double scale = external.norm();
  EXPECT_NEAR(sum.x(), -external.x(), 1e-9 * scale);
  EXPECT_NEAR(sum.y(), -external.y(), 1e-9 * scale);
  const double moment = cross(Vector2(half, 0.0) - hip, F2) + cross(Vector2(-half, 0.0) - hip, F3);
  EXPECT_NEAR(moment, -external_moment, 1e-9 * scale);
  // the outer foot carries more: G2 > G3, and the shear sum points inward
  EXPECT_GT(F2.y(), F3.y());
  EXPECT_LT(sum.x(), 0.0);
}

TEST(DoubleSupport, Case1SettlesAtTheHandSolvedEquilibrium) {
  const PaperBipedParameters p;
  const Equilibrium eq = case1_equilibrium(p, 1.0, 400.0);
  Scenario s = paper_double_support_case(1, p);
  s.simulation.integrator.relative_tolerance = 1e-10;
  s.simulation.integrator.absolute_tolerance = 1e-12;
  const SimulationResult r = run(s);
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "th1"), eq.th1, 1e-7);
  ASSERT_GT(eq.th1, 0.05);  // the torso leans outward, with the centrifugal force
  for (std::size_t i = 1; i < tr.num_rows(); ++i) {
    ASSERT_GT(tr.at(i, "foot2.normal"), tr.at(i, "foot3.normal")) << "t = " << tr.at(i, "time");
    ASSERT_LT(tr.at(i, "foot2.shear") + tr.at(i, "foot3.shear"), 0.0) << "t = " << tr.at(i, "time");
    ASSERT_LT(tr.at(i, "drift_position"), 1e-9);
  }
}

}  // namespace
}  // namespace sepdyn
