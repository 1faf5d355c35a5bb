// Minimal coordinates of a contact mode: states on the constraint manifold with exactly the
// requested coordinates, the derivative's position rows equal to the rates, and output matrices
// that are the derivatives of the recorded signals.

#include "sepdyn/analysis/minimal_chart.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {
namespace {

ScenarioFile example(int n) {
  return load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case" + std::to_string(n) +
                       ".yaml");
}

TEST(MinimalChart, StatesHoldTheContactsAndHaveTheRequestedCoordinates) {
  for (int c : {1, 3}) {
    const ScenarioFile f = example(c);
    const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
    const MinimalChart chart(f.scenario, eq.q, 0.0);
    const Eigen::Index k = chart.size();
    ASSERT_EQ(k, c == 1 ? 1 : 3);  // double support: 5 - 4 constraints; single: 5 - 2
    // the tangent basis is orthonormal and in the null space of the constraint Jacobian
    EXPECT_LT(
        (chart.tangent().transpose() * chart.tangent() - Eigen::MatrixXd::Identity(k, k)).norm(),
        1e-12);
    EXPECT_LT((dynamic_constraint_jacobian(*f.scenario.system, eq.q) * chart.tangent()).norm(),
              1e-12);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd z = 0.2 * Eigen::VectorXd::Random(2 * k);
      Eigen::VectorXd q, qd;
      ASSERT_TRUE(chart.state(z, q, qd));
      const ConstraintResidual r = constraint_residual(*f.scenario.system, q, qd);
      EXPECT_LT(r.position, 1e-12) << r.detail;
      EXPECT_LT(r.velocity, 1e-12) << r.detail;
      EXPECT_LT((chart.coordinates(q, qd) - z).norm(), 1e-12);
      Workspace ws = f.scenario.system->make_workspace();
      Eigen::VectorXd zdot;
      ASSERT_TRUE(chart.derivative(z, ws, zdot));
      EXPECT_LT((zdot.head(k) - z.tail(k)).norm(), 1e-12);  // d xi / dt = xid exactly
    }
  }
}

TEST(MinimalChart, ModeCheckFlagsAPullAndAForceOutsideTheCone) {
  const ScenarioFile f = example(1);
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const MinimalChart chart(f.scenario, eq.q, 0.0);
  Workspace ws = f.scenario.system->make_workspace();
  Eigen::VectorXd zdot;
  ASSERT_TRUE(chart.derivative(Eigen::VectorXd::Zero(2), ws, zdot));
  EXPECT_TRUE(chart.check_mode(ws).holds);
  ws.constrained.contact_force[1] = Vector2(0.0, -1.0);
  EXPECT_FALSE(chart.check_mode(ws).holds);
  EXPECT_EQ(chart.check_mode(ws).contact, 1);
  ws.constrained.contact_force[1] = Vector2(101.0, 100.0);  // mu_s = 1 in case 1
  EXPECT_STREQ(chart.check_mode(ws).why, "outside the friction cone");
}

// C and D are the derivatives of the recorded signals: coordinates read off the tangent, an
// input's own column is the identity, and the linear prediction of a support force is good to
// second order in the perturbation
TEST(OutputMatrices, AreTheDerivativesOfTheRecordedSignals) {
  const ScenarioFile f = example(3);
  const System& system = *f.scenario.system;
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const std::vector<std::string> outputs{"th3",          "th1d",        "u12",
                                         "foot2.normal", "foot2.shear", "cop_x"};
  const Linearization lin = linearize(f.scenario, eq, 0.0, outputs);
  const Eigen::Index k = lin.tangent.cols();
  ASSERT_EQ(lin.C.rows(), 6);
  const auto& dyn = system.dynamic_coordinates();
  const auto row_of = [&](int coordinate) {
    return static_cast<Eigen::Index>(std::find(dyn.begin(), dyn.end(), coordinate) - dyn.begin());
  };
  const int th3 = system.model().coordinate_index("th3"),
            th1 = system.model().coordinate_index("th1");
  EXPECT_LT((lin.C.block(0, 0, 1, k) - lin.tangent.row(row_of(th3))).norm(), 1e-7);
  EXPECT_LT(lin.C.block(0, k, 1, k).norm(), 1e-7);
  EXPECT_LT((lin.C.block(1, k, 1, k) - lin.tangent.row(row_of(th1))).norm(), 1e-7);
  EXPECT_NEAR(lin.D(2, system.model().actuator_index("u12")), 1.0, 1e-7);
  EXPECT_NEAR(lin.output_values[0], eq.q[th3], 1e-12);
  EXPECT_NEAR(lin.output_values[3], eq.contact_force[0][1], 1e-9);
  // second-order accuracy: halving the perturbation quarters the prediction error
  const MinimalChart chart(f.scenario, eq.q, 0.0);
  Workspace ws = system.make_workspace();
  Trajectory columns = make_trajectory(system);
  const Eigen::VectorXd dir = Eigen::VectorXd::Constant(2 * k, 1.0).normalized();
  double previous = 0.0;
  for (double size : {1e-2, 5e-3, 2.5e-3}) {
    Eigen::VectorXd q, qd;
    ASSERT_TRUE(chart.state(size * dir, q, qd));
    Trajectory one = columns;
    ws.modes = system.initial_modes();
    record_sample(system, 0.0, system.make_state(q, qd), ws, one);
    const double actual = one.at(0, "foot2.normal");
    const double predicted = lin.output_values[3] + lin.C.row(3).dot(size * dir);
    const double error = std::abs(actual - predicted);
    EXPECT_GT(std::abs(actual - lin.output_values[3]), 100 * error);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 4.0, 0.4);
    }
    previous = error;
  }
}

TEST(OutputMatrices, AnUnknownSignalIsAnInputErrorListingTheColumns) {
  const ScenarioFile f = example(1);
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  try {
    linearize(f.scenario, eq, 0.0, {"foot9.normal"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--outputs"), std::string::npos) << what;
    EXPECT_NE(what.find("foot9.normal"), std::string::npos) << what;
    EXPECT_NE(what.find("foot2.normal"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sepdyn
