// Equilibria and linearisation in the minimal coordinates of the contact mode, against the hand-
// derived torso dynamics of case 1, the simulated settling, and the nonlinear response.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "sepdyn/analysis/floquet.hpp"
#include "sepdyn/analysis/lqr.hpp"
#include "sepdyn/analysis/lyapunov.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/control/ankle.hpp"
#include "sepdyn/io/analysis_json.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/sim/initial_state.hpp"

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

// A box flat on a conveyor belt, both corners stuck: three coordinates, four rows, nothing
// free. Its equilibrium is found (the corners carry its weight), and the linearisation says
// there is nothing to linearise instead of decomposing an empty matrix (which crashed).
TEST(Linearization, AModeThatHoldsEveryCoordinateHasNothingToLinearise) {
  for (const char* name : {"conveyor", "stack"}) {
    const ScenarioFile f =
        load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/" + name + ".yaml");
    const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
    EXPECT_THAT([&] { linearize(f.scenario, eq, 0.0); },
                ::testing::ThrowsMessage<SimulationError>(
                    ::testing::HasSubstr("linearisation: the contact mode leaves nothing free")))
        << name;
  }
}

TEST(Stability, NeutralEigenvaluesAreMarginalNeitherStableNorUnstable) {
  const Stability a = assess(Eigen::Vector3cd(-1.0, {-0.5, 2.0}, {-0.5, -2.0}));
  EXPECT_STREQ(verdict(a), "stable");
  EXPECT_NEAR(a.settling_time, std::log(50.0) / 0.5, 1e-12);
  const Stability m = assess(Eigen::Vector3cd(-1.0, 1e-12, -1e-12));
  EXPECT_STREQ(verdict(m), "marginal");
  EXPECT_EQ(m.neutral, 2);
  EXPECT_FALSE(m.stable);
  EXPECT_FALSE(m.unstable);
  const Stability u = assess(Eigen::Vector3cd(-1.0, 1e-6, 0.0));
  EXPECT_STREQ(verdict(u), "unstable");
}

// a free platform (dynamic spin, no servo, at rest): its angle is a free coordinate, so the stance
// on it is marginal (a double zero eigenvalue), and its other modes are case 1's without spin
TEST(Linearization, AFreePlatformsAngleIsANeutralMode) {
  const ScenarioFile f = example(1, {"base.spin.mode=dynamic", "base.spin.inertia=200",
                                     "base.spin.profile={type: constant, value: 0}"});
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const Stability st = assess(linearize(f.scenario, eq, 0.0).eigenvalues);
  EXPECT_STREQ(verdict(st), "marginal");
  EXPECT_EQ(st.neutral, 2);
  // a platform made to turn has no equilibrium at rest, and the analysis says why
  const ScenarioFile turning = example(1, {"base.spin.mode=dynamic", "base.spin.inertia=200"});
  try {
    find_equilibrium(turning.scenario, 0.0);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("dynamic base coordinate 'beta' moves"), std::string::npos)
        << e.what();
  }
}

// a sprung cart (base x dynamic) under case 1's stance on the spinning platform: the equilibrium
// carries the cart outward until its spring holds the body's centrifugal load, which the feet
// pass on as shear; and it is where the simulation settles
TEST(Linearization, ADynamicBaseCoordinateKeepsItsEquilibriumValue) {
  const double k = 5000;
  const ScenarioFile f = example(1, {"base.x={mode: dynamic, inertia: 20, damping: 400, "
                                     "stiffness: 5000, profile: {type: constant, value: 0}}"});
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const Model& model = f.scenario.system->model();
  const double xb = eq.q[model.base_coordinates()[0].index];
  const double shear = eq.contact_force[0][0] + eq.contact_force[1][0];
  EXPECT_GT(xb, 0.04);
  EXPECT_NEAR(k * xb, -shear, 1e-8 * k * xb);  // the cart's balance
  const SimulationResult r = run(f.scenario);  // 10 s from rest, 2 % settling in about 2 s
  ASSERT_TRUE(r.completed) << r.error;
  const std::size_t last = r.trajectory.num_rows() - 1;
  for (const int c : f.scenario.system->dynamic_coordinates()) {  // the spin angle turns on
    EXPECT_NEAR(r.trajectory.at(last, model.coordinates()[c].name), eq.q[c], 1e-7)
        << model.coordinates()[c].name;
  }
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

// A rider pumping on a skateboard with the ankle: the board rolls, and nothing brings it back
// to where it was. That direction's multiplier is 1 (to the construction's accuracy), the
// rolling speed's decays through the wheels' rolling resistance: marginal, not unstable.
TEST(Floquet, ABoardFreeToRollIsMarginalNotUnstable) {
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/skateboard/pump.yaml");
  ASSERT_GT(f.disturbance_period, 0.0);
  const Floquet fl = floquet(f.scenario, f.disturbance_period);
  ASSERT_EQ(fl.multipliers.size(), 2);  // the board's roll and its rate
  std::vector<double> moduli = {std::abs(fl.multipliers[0]), std::abs(fl.multipliers[1])};
  std::sort(moduli.begin(), moduli.end());
  EXPECT_NEAR(moduli[1], 1.0, kFloquetNeutralBand);
  EXPECT_LT(moduli[0], 0.9);
  EXPECT_EQ(fl.neutral, 1);
  EXPECT_FALSE(fl.stable);
  EXPECT_FALSE(fl.unstable);
  EXPECT_STREQ(verdict(fl), "marginal");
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

namespace sepdyn {
namespace {

TEST(Lqr, ScalarRiccatiHasItsClosedForm) {
  // a x + b u, cost q x^2 + r u^2: X = r (a + sqrt(a^2 + b^2 q / r)) / b^2
  Eigen::MatrixXd A(1, 1), B(1, 1), Q(1, 1), R(1, 1);
  A << 1.0;
  B << 2.0;
  Q << 3.0;
  R << 4.0;
  EXPECT_NEAR(solve_care(A, B, Q, R)(0, 0), 4.0 * (1.0 + std::sqrt(1.0 + 4.0 * 3.0 / 4.0)) / 4.0,
              1e-12);
}

TEST(Lqr, SolvesTheRiccatiEquationAndStabilises) {
  Eigen::MatrixXd A(4, 4), B(4, 2);
  A << 0, 1, 0, 0, 3, -0.1, 1, 0, 0, 0, 0, 1, -1, 0, 2, -0.2;  // two unstable modes
  B << 0, 0, 1, 0, 0, 0, 0.5, 1;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(4, 4),
                        R = 0.1 * Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd X = solve_care(A, B, Q, R);
  const Eigen::MatrixXd residual =
      A.transpose() * X + X * A - X * B * R.inverse() * B.transpose() * X + Q;
  EXPECT_LT(residual.norm(), 1e-9 * X.norm());
  EXPECT_GT(X.llt().matrixL().toDenseMatrix().diagonal().minCoeff(), 0.0);  // X > 0
  const Eigen::MatrixXd K = lqr(A, B, Q, R);
  EXPECT_TRUE(assess(Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues()).stable);
  EXPECT_FALSE(assess(Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues()).stable);
}

TEST(Lqr, HipTorquesWithFullStateFeedbackHoldTheSingleSupportStance) {
  // the co-activation law cannot hold case 3 without an ankle (a saddle), but the body on its
  // point foot is controllable through the hip torques: LQR on the linearisation stabilises it
  const ScenarioFile f = example(3, {"controller[1].kp=0", "controller[1].kd=0"});
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const Linearization lin = linearize(f.scenario, eq, 0.0);
  EXPECT_FALSE(assess(lin.eigenvalues).stable);
  const Eigen::Index k = lin.tangent.cols();
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2 * k, 2 * k);
  const Eigen::MatrixXd R = 1e-4 * Eigen::MatrixXd::Identity(lin.B.cols(), lin.B.cols());
  // the hips only: the ankle actuators' columns are removed
  Eigen::MatrixXd Bh = lin.B.leftCols(3);
  const Eigen::MatrixXd K = lqr(lin.A, Bh, Q, R.topLeftCorner(3, 3));
  EXPECT_TRUE(assess(Eigen::EigenSolver<Eigen::MatrixXd>(lin.A - Bh * K).eigenvalues()).stable);
  // and on the nonlinear model: from the equilibrium with a push, the stance holds
  const DesignedFeedback d = design_lqr(f.scenario, eq, lin, 1.0, 1e-4, {0, 1, 2});
  const System& old = *f.scenario.system;
  const Model& model = old.model();
  std::vector<ContactSpec> contacts;
  for (const auto& c : old.contacts()) contacts.push_back(c.spec);
  // the scenario's co-activation law (K E', L E' on th1..th3) plus the designed feedback
  const int n = model.num_coordinates(), nu = model.num_actuators();
  Eigen::MatrixXd ckp = Eigen::MatrixXd::Zero(nu, n), ckd = ckp;
  const double K3[3] = {300, 300, 200}, L3[3] = {50, 50, 50};
  for (int a = 0; a < 3; ++a) {
    for (int c = 2; c < 5; ++c) {
      ckp(a, c) = K3[a] * model.actuator_map()(c, a);
      ckd(a, c) = L3[a] * model.actuator_map()(c, a);
    }
  }
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(n);
  ref[3] = ref[4] = std::numbers::pi;
  std::vector<std::unique_ptr<Controller>> parts;
  parts.push_back(
      std::make_unique<LinearFeedback>(model, ckp, ckd, ref, Eigen::VectorXd::Zero(nu)));
  parts.push_back(std::make_unique<LinearFeedback>(model, d.kp, d.kd, d.reference, d.offset));
  Scenario s;
  s.system =
      std::make_unique<System>(model, contacts, std::make_unique<SumController>(std::move(parts)));
  s.q0 = eq.q;
  s.qd0 = Eigen::VectorXd::Zero(eq.q.size());
  s.qd0[2] = 0.05;  // push the torso
  Eigen::VectorXd qd = s.qd0;
  project_onto_constraints(*s.system, s.q0, qd);
  s.qd0 = qd;
  s.qd0[5] = 1.0;
  s.simulation = f.scenario.simulation;
  s.simulation.end_time = 5.0;
  const SimulationResult r = run(s);
  ASSERT_TRUE(r.completed) << r.error;
  double worst = 0.0;
  for (double v : r.trajectory.series("th2")) worst = std::max(worst, std::abs(v - eq.q[3]));
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(r.trajectory.at(r.trajectory.num_rows() - 1, "th2"), eq.q[3], 1e-4);  // back to rest
}

}  // namespace
}  // namespace sepdyn
