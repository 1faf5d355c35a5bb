// The paper's second reduction step: in double support the stance legs are held by their
// contacts and the hip cannot move, so the body reduces to one coordinate, the torso angle about
// a fixed hip. Integrated on its own, and with the legs' forces then following from statics, this
// minimal model must give the full constrained model's angles and support forces.

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double m1 = 50, m2 = 12, m3 = 12, k1 = 0.28, k2 = 0.46, I1 = 3.25, g = 10, r = 3;
constexpr double w = 1.0;  // case 1: betad = 1

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// the torso about the fixed hip: I_h th'' = tau + m1 g k1 sin th + m1 w^2 (r + k1 sin th) k1 cos th
double torso_acceleration(double th, double thd) {
  const double tau = -800 * th - 80 * thd;  // u12 - u13 of the hip PD
  return (tau + m1 * g * k1 * std::sin(th) +
          m1 * w * w * (r + k1 * std::sin(th)) * k1 * std::cos(th)) /
         (I1 + m1 * k1 * k1);
}

// foot forces [F2x, F2y, F3x, F3y] from the torso's state: its Newton equation gives the hip's
// force on it, and each still leg balances forces and moments about its foot
Eigen::Vector4d foot_forces(double th, double thd) {
  const double s = std::sin(std::numbers::pi / 4);
  const Eigen::Vector2d hip(0.0, std::cos(std::numbers::pi / 4)), foot2(s, 0.0), foot3(-s, 0.0);
  const double thdd = torso_acceleration(th, thd);
  const Eigen::Vector2d com1 = hip + k1 * Eigen::Vector2d(std::sin(th), std::cos(th));
  const Eigen::Vector2d a1 = k1 * (thdd * Eigen::Vector2d(std::cos(th), -std::sin(th)) -
                                   thd * thd * Eigen::Vector2d(std::sin(th), std::cos(th)));
  const Eigen::Vector2d R =
      m1 * a1 - Eigen::Vector2d(m1 * w * w * (r + com1.x()), -m1 * g);  // legs on torso
  const double u12 = -(400 * th + 40 * thd), u13 = -u12;
  // unknowns z = [H2, H3, F2, F3]: H_i the torso's force on leg i at the hip
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 1> b = Eigen::Matrix<double, 8, 1>::Zero();
  A.block<2, 2>(0, 0).setIdentity();  // H2 + H3 = -R
  A.block<2, 2>(0, 2).setIdentity();
  b.segment<2>(0) = -R;
  const Eigen::Vector2d feet[2] = {foot2, foot3};
  const double mass[2] = {m2, m3}, k[2] = {k2, k2};
  const double dir[2][2] = {{s, -s}, {-s, -s}};  // leg directions (sin th_i, cos th_i)
  const double torque_ccw[2] = {u12, -u13};      // leg 2 gets -u12 (cw), leg 3 gets +u13 (cw)
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d com = hip + k[i] * Eigen::Vector2d(dir[i][0], dir[i][1]);
    const Eigen::Vector2d f(mass[i] * w * w * (r + com.x()), -mass[i] * g);
    const int row = 2 + 3 * i;
    // H_i + F_i + f = 0
    A.block<2, 2>(row, 2 * i).setIdentity();
    A.block<2, 2>(row, 4 + 2 * i).setIdentity();
    b.segment<2>(row) = -f;
    // moments about the foot: (hip - foot) x H_i + (com - foot) x f + tau = 0
    const Eigen::Vector2d lever = hip - feet[i];
    A(row + 2, 2 * i) = -lever.y();
    A(row + 2, 2 * i + 1) = lever.x();
    b(row + 2) = -cross(com - feet[i], f) - torque_ccw[i];
  }
  const Eigen::Matrix<double, 8, 1> z = A.fullPivLu().solve(b);
  EXPECT_LT((A * z - b).norm(), 1e-8);
  return z.tail<4>();
}

TEST(SecondReduction, OneCoordinateTorsoModelGivesTheFullModelsAnglesAndForces) {
  ScenarioFile f = load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml",
                                 {"simulation.rtol=1e-11", "simulation.atol=1e-12"});
  const SimulationResult full = run(f.scenario);
  ASSERT_TRUE(full.completed) << full.error;
  const Trajectory& tr = full.trajectory;
  // the minimal model: one second-order ODE, RK4 at 1e-4 s
  double th = 0.0, thd = 0.0, t = 0.0;
  const double h = 1e-4;
  double worst_angle = 0.0, worst_force = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    while (t < tr.at(i, "time") - 1e-12) {
      const double k1a = thd, k1b = torso_acceleration(th, thd);
      const double k2a = thd + 0.5 * h * k1b, k2b = torso_acceleration(th + 0.5 * h * k1a, k2a);
      const double k3a = thd + 0.5 * h * k2b, k3b = torso_acceleration(th + 0.5 * h * k2a, k3a);
      const double k4a = thd + h * k3b, k4b = torso_acceleration(th + h * k3a, k4a);
      th += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
      thd += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
      t += h;
    }
    worst_angle = std::max(worst_angle, std::abs(tr.at(i, "th1") - th));
    const Eigen::Vector4d F = foot_forces(th, thd);
    const double full_forces[4] = {tr.at(i, "foot2.shear"), tr.at(i, "foot2.normal"),
                                   tr.at(i, "foot3.shear"), tr.at(i, "foot3.normal")};
    for (int c = 0; c < 4; ++c)
      worst_force = std::max(worst_force, std::abs(full_forces[c] - F[c]));
  }
  EXPECT_LT(worst_angle, 1e-7);  // rad
  EXPECT_LT(worst_force, 1e-4);  // N, against forces of 200-500 N
  // and the legs do not move in the full model: the hip stays put
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    ASSERT_NEAR(tr.at(i, "th2"), 3 * std::numbers::pi / 4, 1e-9);
    ASSERT_NEAR(tr.at(i, "th3"), 5 * std::numbers::pi / 4, 1e-9);
  }
}

}  // namespace
}  // namespace sepdyn
