// The hot paths allocate nothing: kinematics, M, h, the constrained solve and the whole
// right-hand side, in double and single support, and with redundant stuck rows beside a sliding
// contact (the least-norm solve of a singular, unsymmetric Schur complement).

#include "support/alloc_counter.hpp"
#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/integrator.hpp"
#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

void expect_rhs_allocation_free(const System& system, const Eigen::VectorXd& q) {
  Workspace ws = system.make_workspace();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  qd[5] = 1.0;
  const Eigen::VectorXd x = system.make_state(q, qd);
  Eigen::VectorXd xdot(x.size());
  ASSERT_TRUE(system.derivative(0.1, x.data(), xdot.data(), ws));
  test::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) system.derivative(0.1 + i * 0.01, x.data(), xdot.data(), ws);
  EXPECT_EQ(counter.count(), 0);
}

TEST(Allocation, CounterSeesAllocations) {
  // guard: the counter is live, so a zero below means something
  test::AllocationCounter counter;
  auto* v = new std::vector<double>(100);
  Eigen::VectorXd e(1000);
  e.setZero();
  delete v;
  EXPECT_GE(counter.count(), 2);
}

TEST(Allocation, DoubleSupportRightHandSide) {
  const Scenario s = paper_double_support_case(2);
  expect_rhs_allocation_free(*s.system, s.q0);
}

// Odeint's Dormand-Prince: its steps, its dense output at the samples and its event checks, on
// paper case 2 (a time-varying spin: every step's event functions are new)
TEST(Allocation, OdeintDopri5StepsAndInterpolates) {
  const Scenario s = paper_double_support_case(2);
  IntegratorOptions o;
  o.kind = IntegratorKind::OdeintDopri5;
  const auto integrator = make_integrator(*s.system, o);
  Eigen::VectorXd x = s.system->make_state(s.q0, s.qd0);
  integrator->reset(0.0, x);
  ASSERT_FALSE(integrator->advance(0.01, x).event);
  test::AllocationCounter counter;
  for (int i = 2; i <= 200; ++i) ASSERT_FALSE(integrator->advance(0.01 * i, x).event);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(integrator->stats().steps, 20);
}

TEST(Allocation, SingleSupportRightHandSide) {
  const PaperBipedParameters p;
  Model model = paper_biped(p);
  auto pd = paper_hip_pd(model);
  const System system(std::move(model), paper_single_support(), std::move(pd));
  Eigen::VectorXd q(6);
  q << 0.0, 1.28, 0.0, 3.14159, 3.14159, 0.0;
  expect_rhs_allocation_free(system, q);
}

TEST(Allocation, DynamicsOfTheFeatureModel) {
  const Model model = test::feature_model();
  Data data(model);
  const Eigen::VectorXd q = test::random_vector(model.num_coordinates(), 3);
  const Eigen::VectorXd qd = test::random_vector(model.num_coordinates(), 4);
  test::AllocationCounter counter;
  forward_kinematics(model, data, q, qd);
  mass_matrix(model, data);
  bias_forces(model, data);
  EXPECT_EQ(counter.count(), 0);
}

// three stacked boxes: the lower two held on two corners each (four rows where three would fix
// each box: redundant), the top one sliding on one corner
TEST(Allocation, RedundantRowsBesideASlidingContact) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/stack.yaml");
  const System& system = *file.scenario.system;
  Workspace ws = system.make_workspace();
  ws.modes = ModeSet{ContactMode::Stuck, ContactMode::Stuck,   ContactMode::Stuck,
                     ContactMode::Stuck, ContactMode::Sliding, ContactMode::Separated};
  ws.modes.slip[4] = 1;
  const Eigen::VectorXd x =
      system.make_state(file.scenario.q0, Eigen::VectorXd::Zero(file.scenario.q0.size()));
  Eigen::VectorXd xdot(x.size());
  ASSERT_TRUE(system.derivative(0.0, x.data(), xdot.data(), ws));
  ASSERT_TRUE(ws.constrained.redundant);
  ASSERT_FALSE(ws.constrained.symmetric);
  test::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) system.derivative(0.01 * i, x.data(), xdot.data(), ws);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace sepdyn
