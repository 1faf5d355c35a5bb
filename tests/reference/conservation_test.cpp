// Conservation laws: energy of passive systems, energy and angular momentum about the axis of a
// freely spinning platform carrying the biped, and the spin slowing as the body leans outward.

#include <cmath>
#include <numbers>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/model/paper_biped.hpp"
#include "sepdyn/sim/paper_cases.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {
namespace {

SimulationOptions tight(double end_time, IntegratorKind kind = IntegratorKind::ArkodeErk) {
  SimulationOptions o;
  o.end_time = end_time;
  o.output_interval = 0.05;
  o.integrator.kind = kind;
  o.integrator.relative_tolerance = 1e-12;
  o.integrator.absolute_tolerance = 1e-13;
  return o;
}

// largest |E(t) - E(0)| relative to the energy scale max_t (T + |V|)
double relative_energy_drift(const Trajectory& tr, double scale) {
  const std::vector<double> e = tr.series("energy");
  double drift = 0.0;
  for (double v : e) drift = std::max(drift, std::abs(v - e.front()));
  return drift / scale;
}

TEST(Conservation, DoublePendulumConservesEnergy) {
  const double m1 = 1.0, l1 = 1.0, m2 = 0.7, l2 = 0.8, g = 9.81;
  System system(test::double_pendulum(m1, l1, m2, l2, g), {}, nullptr);
  Eigen::VectorXd q(2), qd(2);
  q << 1.2, -0.6;
  qd << 0.0, 1.5;
  const SimulationResult r = simulate(system, system.make_state(q, qd), tight(10.0));
  ASSERT_TRUE(r.completed) << r.error;
  const double scale = (m1 + m2) * g * (l1 + l2);
  EXPECT_LT(relative_energy_drift(r.trajectory, scale), 1e-8);
  // the motion is not trivial: the lower link swings through a wide range
  const auto th2 = r.trajectory.series("th2");
  EXPECT_GT(*std::max_element(th2.begin(), th2.end()) - *std::min_element(th2.begin(), th2.end()),
            1.0);
}

TEST(Conservation, DoublePendulumMassMatrixIsTheClosedForm) {
  // point masses, relative angles: M11 = m1 l1^2 + m2 (l1^2 + l2^2 + 2 l1 l2 cos th2),
  // M12 = m2 (l2^2 + l1 l2 cos th2), M22 = m2 l2^2
  const double m1 = 1.0, l1 = 1.0, m2 = 0.7, l2 = 0.8, th2 = 0.9;
  const Model model = test::double_pendulum(m1, l1, m2, l2, 9.81);
  Data data(model);
  Eigen::VectorXd q(2);
  q << 0.4, th2;
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(2));
  const MatrixN& M = mass_matrix(model, data);
  const double c = std::cos(th2);
  EXPECT_NEAR(M(0, 0), m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c), 1e-14);
  EXPECT_NEAR(M(0, 1), m2 * (l2 * l2 + l1 * l2 * c), 1e-14);
  EXPECT_NEAR(M(1, 1), m2 * l2 * l2, 1e-14);
}

class BipedInFlight : public ::testing::TestWithParam<double> {};

TEST_P(BipedInFlight, ConservesEnergy) {
  PaperBipedParameters p;
  p.g = GetParam();
  System system(paper_biped(p, paper_spin_constant_rate(0.0)), {}, nullptr);
  const Eigen::VectorXd q = paper_double_support_pose(p, 0.5, 0.2);
  Eigen::VectorXd qd(6);
  qd << 0.3, 2.0, 1.5, -2.0, 3.0, 0.0;
  const SimulationResult r = simulate(system, system.make_state(q, qd), tight(10.0));
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  double scale = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i)
    scale = std::max(scale, std::abs(tr.at(i, "energy")));
  EXPECT_LT(relative_energy_drift(tr, scale), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Gravity, BipedInFlight, ::testing::Values(0.0, 10.0));

// the biped pinned in double support on a platform that spins freely (no servo, no damping)
System free_spin_system(double platform_inertia, std::unique_ptr<Controller> controller) {
  BaseCoordinateSpec spin;
  spin.axis = BaseAxis::Spin;
  spin.mode = BaseMode::Dynamic;
  spin.inertia = platform_inertia;
  spin.profile = MotionProfile::constant_rate(0.0, 1.0);
  Model model = paper_biped({}, spin);
  if (!controller) controller = std::make_unique<ZeroController>();
  // feet pinned (bilateral): the falling torso would otherwise lift a foot, and the impact at
  // its touchdown takes energy away
  auto feet = paper_double_support(std::sin(std::numbers::pi / 4));
  for (auto& f : feet) f.unilateral = false;
  return System(std::move(model), feet, std::move(controller));
}

TEST(Conservation, FreelySpinningPlatformConservesEnergyAndAngularMomentum) {
  const System system = free_spin_system(20.0, nullptr);
  const PaperBipedParameters p;
  Eigen::VectorXd q = paper_double_support_pose(p, std::sin(std::numbers::pi / 4), 0.3);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  qd[5] = 1.0;
  const SimulationResult r =
      simulate(system, system.make_state(q, qd), tight(10.0, IntegratorKind::ArkodeErk));
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  const auto H = tr.series("spin_momentum");
  const auto betad = tr.series("betad");
  double h_drift = 0.0, e_scale = 0.0;
  for (std::size_t i = 0; i < H.size(); ++i) {
    h_drift = std::max(h_drift, std::abs(H[i] - H[0]));
    e_scale = std::max(e_scale, std::abs(tr.at(i, "energy")));
  }
  EXPECT_LT(h_drift / std::abs(H[0]), 1e-8);
  EXPECT_LT(relative_energy_drift(tr, e_scale), 1e-8);
  // the passive torso falls about the hip, moving mass and so changing the spin rate
  EXPECT_GT(
      *std::max_element(betad.begin(), betad.end()) - *std::min_element(betad.begin(), betad.end()),
      1e-3);
}

TEST(Conservation, LeaningOutwardSlowsTheSpinAsAngularMomentumPredicts) {
  const PaperBipedParameters p;
  const double platform_inertia = 5.0;
  Model probe = paper_biped(
      {}, BaseCoordinateSpec{
              .axis = BaseAxis::Spin, .mode = BaseMode::Dynamic, .inertia = platform_inertia});
  // hip PD drives the torso to lean outward towards th1 = 0.5
  Eigen::MatrixXd kp = Eigen::MatrixXd::Zero(3, 6), kd = Eigen::MatrixXd::Zero(3, 6);
  kp(0, 2) = 400.0;
  kd(0, 2) = 60.0;
  kp(1, 2) = -400.0;
  kd(1, 2) = -60.0;
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(6);
  ref[2] = 0.5;
  auto pd = std::make_unique<LinearFeedback>(probe, kp, kd, ref, Eigen::VectorXd::Zero(3));
  const System system = free_spin_system(platform_inertia, std::move(pd));
  const Eigen::VectorXd q = paper_double_support_pose(p, std::sin(std::numbers::pi / 4), 0.0);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  qd[5] = 1.0;
  const SimulationResult r = simulate(system, system.make_state(q, qd), tight(8.0));
  ASSERT_TRUE(r.completed) << r.error;
  const auto& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  // moment of inertia about the axis from the biped's geometry, by hand
  auto axis_inertia = [&](std::size_t row) {
    const double x = tr.at(row, "x"), th1 = tr.at(row, "th1"), th2 = tr.at(row, "th2"),
                 th3 = tr.at(row, "th3");
    const double hip_x = x - p.k1 * std::sin(th1);
    const double x2 = hip_x + p.k2 * std::sin(th2), x3 = hip_x + p.k3 * std::sin(th3);
    return platform_inertia + p.m1 * std::pow(p.r + x, 2) + p.m2 * std::pow(p.r + x2, 2) +
           p.m3 * std::pow(p.r + x3, 2) + p.I1 + p.I2 + p.I3;
  };
  const double H0 = axis_inertia(0) * tr.at(0, "betad");
  const double predicted = H0 / axis_inertia(last);
  ASSERT_GT(tr.at(last, "th1"), 0.4);  // the torso did lean outward
  EXPECT_LT(tr.at(last, "betad"), 0.99 * tr.at(0, "betad"));
  EXPECT_NEAR(tr.at(last, "betad"), predicted, 1e-8 * predicted);
}

}  // namespace
}  // namespace sepdyn
