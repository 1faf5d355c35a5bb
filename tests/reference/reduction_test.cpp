// The reduction (Eq. 9-11): a dynamic platform with a large inertia and a stiff servo tracking
// the profile approaches the run with the platform prescribed; the error shrinks as they grow.

#include <cmath>
#include <numbers>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

SimulationResult run_case1(const BaseCoordinateSpec& spin) {
  const PaperBipedParameters p;
  Model model = paper_biped(p, spin);
  auto pd = paper_hip_pd(model);
  System system(std::move(model), paper_double_support(std::sin(std::numbers::pi / 4)),
                std::move(pd));
  const Eigen::VectorXd q = paper_double_support_pose(p, std::sin(std::numbers::pi / 4));
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  qd[5] = 1.0;  // the platform starts at its target rate
  SimulationOptions o;
  o.end_time = 2.0;
  o.output_interval = 0.01;
  o.integrator.kind = IntegratorKind::CvodeBdf;
  o.integrator.relative_tolerance = 1e-10;
  o.integrator.absolute_tolerance = 1e-12;
  return simulate(system, system.make_state(q, qd), o);
}

double max_difference(const Trajectory& a, const Trajectory& b, const std::string& column) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.num_rows(); ++i) {
    d = std::max(d, std::abs(a.at(i, column) - b.at(i, column)));
  }
  return d;
}

TEST(Reduction, DynamicPlatformApproachesThePrescribedOne) {
  const SimulationResult reference = run_case1(paper_spin_constant_rate(1.0));
  ASSERT_TRUE(reference.completed) << reference.error;
  double previous_angle = INFINITY, previous_force = INFINITY;
  for (double inertia : {1e2, 1e3, 1e4}) {
    BaseCoordinateSpec spin;
    spin.axis = BaseAxis::Spin;
    spin.mode = BaseMode::Dynamic;
    spin.profile = MotionProfile::constant_rate(0.0, 1.0);
    spin.inertia = inertia;
    // servo bandwidth sqrt(gain / inertia) grows with the inertia; critically damped
    const double gain = 1e2 * inertia * inertia;
    spin.servo = {.gain = gain, .kp = 1.0, .ki = 0.0, .kd = 2.0 * std::sqrt(inertia / gain)};
    const SimulationResult r = run_case1(spin);
    ASSERT_TRUE(r.completed) << r.error;
    const double angle = max_difference(r.trajectory, reference.trajectory, "th1");
    const double force = max_difference(r.trajectory, reference.trajectory, "foot2.normal");
    EXPECT_LT(angle, previous_angle) << "inertia " << inertia;
    EXPECT_LT(force, previous_force) << "inertia " << inertia;
    previous_angle = angle;
    previous_force = force;
  }
  // at the largest inertia and gain the two agree closely
  EXPECT_LT(previous_angle, 1e-6);
  EXPECT_LT(previous_force, 1e-3);
}

}  // namespace
}  // namespace sepdyn
