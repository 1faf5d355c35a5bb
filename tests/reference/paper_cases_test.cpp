// The paper's four cases, run from their example files, against expectations derived by hand:
// Newton's law for the whole body in every sample, the static balance of case 1, the torso's
// settle time from its linearised one-degree-of-freedom dynamics, and the single-support lean.

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/model/paper_biped.hpp"

namespace sepdyn {
namespace {

const PaperBipedParameters kP;
const double kWeight = (kP.m1 + kP.m2 + kP.m3) * kP.g;

struct CaseRun {
  ScenarioFile file;
  SimulationResult result;
  const Trajectory& tr() const { return result.trajectory; }
};

CaseRun run_example(int number,
                    const std::vector<std::string>& overrides = {},
                    bool must_complete = true) {
  CaseRun r{load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case" +
                              std::to_string(number) + ".yaml",
                          overrides),
            {}};
  r.result = run(r.file.scenario);
  if (must_complete) {
    EXPECT_TRUE(r.result.completed) << r.result.error;
  }
  return r;
}

// centres of mass of torso, leg 2, leg 3 from a sample, by the reference's geometry
std::array<Vector2, 3> centres(const Trajectory& tr, std::size_t i) {
  const double x = tr.at(i, "x"), y = tr.at(i, "y"), th1 = tr.at(i, "th1"), th2 = tr.at(i, "th2"),
               th3 = tr.at(i, "th3");
  const Vector2 hip(x - kP.k1 * std::sin(th1), y - kP.k1 * std::cos(th1));
  return {Vector2(x, y), hip + kP.k2 * Vector2(std::sin(th2), std::cos(th2)),
          hip + kP.k3 * Vector2(std::sin(th3), std::cos(th3))};
}

// Newton for the whole body in the spinning frame, in every interior sample:
//   sum of foot forces = sum m a - weight - centrifugal (a by central differences of the samples)
void expect_newton_in_every_sample(const Trajectory& tr,
                                   const std::vector<std::string>& feet,
                                   double tolerance,
                                   std::size_t first = 1) {
  const double m[3] = {kP.m1, kP.m2, kP.m3};
  const double dt = tr.at(1, "time") - tr.at(0, "time");
  for (std::size_t i = first; i + 1 < tr.num_rows(); ++i) {
    const auto prev = centres(tr, i - 1), now = centres(tr, i), next = centres(tr, i + 1);
    const double w = tr.at(i, "betad");
    Vector2 expected = Vector2::Zero();
    for (int b = 0; b < 3; ++b) {
      const Vector2 a = (next[b] - 2.0 * now[b] + prev[b]) / (dt * dt);
      expected += m[b] * a - m[b] * Vector2(w * w * (kP.r + now[b].x()), -kP.g);
    }
    Vector2 sum = Vector2::Zero();
    for (const auto& f : feet) sum += Vector2(tr.at(i, f + ".shear"), tr.at(i, f + ".normal"));
    ASSERT_NEAR(sum.x(), expected.x(), tolerance) << "t = " << tr.at(i, "time");
    ASSERT_NEAR(sum.y(), expected.y(), tolerance) << "t = " << tr.at(i, "time");
  }
}

TEST(PaperCase1, SettlesAtTheStaticBalanceWithTheOuterFootLoaded) {
  const CaseRun r = run_example(1);
  const Trajectory& tr = r.tr();
  expect_newton_in_every_sample(tr, {"foot2", "foot3"}, 0.5);
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    ASSERT_GT(tr.at(i, "foot2.normal"), tr.at(i, "foot3.normal")) << "t = " << tr.at(i, "time");
    ASSERT_LT(tr.at(i, "foot2.shear") + tr.at(i, "foot3.shear"), 0.0) << "t = " << tr.at(i, "time");
  }
  // final: no acceleration, so the feet carry exactly the weight and the centrifugal force
  const std::size_t last = tr.num_rows() - 1;
  const auto c = centres(tr, last);
  double centrifugal = 0.0;
  const double m[3] = {kP.m1, kP.m2, kP.m3};
  for (int b = 0; b < 3; ++b) centrifugal += m[b] * (kP.r + c[b].x());
  EXPECT_NEAR(tr.at(last, "foot2.normal") + tr.at(last, "foot3.normal"), kWeight, 1e-6 * kWeight);
  EXPECT_NEAR(tr.at(last, "foot2.shear") + tr.at(last, "foot3.shear"), -centrifugal,
              1e-6 * kWeight);
}

// The example's integrator (Odeint's Dormand-Prince at rtol 1e-8) against ARKODE Verner at rtol
// 1e-13, every coordinate and rate at every sample, over the gains a sweep of it spans. BDF at
// rtol 1e-9, atol 1e-11, the example's settings before, misses both bounds (3.9e-10 rad and
// 5.5e-9 rad/s at the worst of these gains).
TEST(PaperCase1, TheShippedSettingsFollowATightReference) {
  for (const char* kp : {"300", "400", "700", "1500"}) {
    const std::string gain = std::string("controller.kp=") + kp;
    const CaseRun shipped = run_example(1, {gain});
    ASSERT_EQ(shipped.file.scenario.simulation.integrator.kind, IntegratorKind::OdeintDopri5);
    const CaseRun reference = run_example(1, {gain, "simulation.integrator=arkode-erk",
                                              "simulation.rtol=1e-13", "simulation.atol=1e-15"});
    const Trajectory &a = shipped.tr(), &b = reference.tr();
    ASSERT_EQ(a.num_rows(), b.num_rows());
    double angle = 0.0, rate = 0.0;
    for (const char* c : {"x", "y", "th1", "th2", "th3"}) {
      for (std::size_t i = 0; i < a.num_rows(); ++i) {
        angle = std::max(angle, std::abs(a.at(i, c) - b.at(i, c)));
        const std::string d = std::string(c) + "d";
        rate = std::max(rate, std::abs(a.at(i, d) - b.at(i, d)));
      }
    }
    EXPECT_LT(angle, 1e-10) << kp;
    EXPECT_LT(rate, 1.5e-9) << kp;
  }
}

TEST(PaperCase1, TorsoSettlesAsItsLinearisedDynamicsPredict) {
  const CaseRun r = run_example(1);
  const Trajectory& tr = r.tr();
  // the hip is fixed in double support: I_h th'' = -800 th - 80 th' + m1 g k1 sin th
  //                                              + m1 w^2 (r + k1 sin th) k1 cos th
  const double Ih = kP.I1 + kP.m1 * kP.k1 * kP.k1, w = 1.0;
  double th = 0.0;  // equilibrium by Newton
  for (int i = 0; i < 50; ++i) {
    const double f = -800 * th + kP.m1 * kP.g * kP.k1 * std::sin(th) +
                     kP.m1 * w * w * (kP.r + kP.k1 * std::sin(th)) * kP.k1 * std::cos(th);
    const double df = -800 + kP.m1 * kP.g * kP.k1 * std::cos(th) +
                      kP.m1 * w * w * kP.k1 * (kP.k1 * std::cos(2 * th) - kP.r * std::sin(th));
    th -= f / df;
  }
  const double k = -(-800 + kP.m1 * kP.g * kP.k1 * std::cos(th) +
                     kP.m1 * w * w * kP.k1 * (kP.k1 * std::cos(2 * th) - kP.r * std::sin(th)));
  const double sigma = 80.0 / (2 * Ih), wd = std::sqrt(k / Ih - sigma * sigma);
  // 2 % settle time of the linear step response th*(1 - e^(-s t)(cos wd t + s/wd sin wd t))
  double predicted = 0.0;
  for (double t = 0.0; t < 5.0; t += 1e-4) {
    const double e =
        std::exp(-sigma * t) * std::abs(std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    if (e > 0.02) predicted = t;
  }
  const double simulated = settle_time(tr.series("time"), tr.series("th1"), 0.0);
  EXPECT_NEAR(tr.at(tr.num_rows() - 1, "th1"), th, 1e-7);
  EXPECT_NEAR(simulated, predicted, 0.03);  // sampling 0.01 s, and a 0.064 rad nonlinearity
  EXPECT_LT(simulated, 0.7);                // the paper: within 0.6 s
}

TEST(PaperCase2, ForcesFollowTheDisturbanceAndTheShearStaysInward) {
  const CaseRun r = run_example(2);
  const Trajectory& tr = r.tr();
  expect_newton_in_every_sample(tr, {"foot2", "foot3"}, 0.5);
  // the total shear points inward (negative) except for a brief, small outward excursion each
  // time betad passes through zero and the centrifugal load vanishes (the paper says "stays
  // negative"; see docs/paper-cases.md)
  double most_inward = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double shear = tr.at(i, "foot2.shear") + tr.at(i, "foot3.shear");
    most_inward = std::min(most_inward, shear);
    if (shear > 0.0) {
      ASSERT_LT(std::abs(tr.at(i, "betad")), 0.3) << "t = " << tr.at(i, "time");
    }
    ASSERT_LT(shear, 20.0) << "t = " << tr.at(i, "time");  // against about -430 N at peak
  }
  EXPECT_LT(most_inward, -200.0);
  // the outer foot's normal force swings with betad^2 between about the static weight share and
  // more (paper: 380 to 540 N)
  const auto g2 = tr.series("foot2.normal");
  const double lo = *std::min_element(g2.begin() + 100, g2.end());
  const double hi = *std::max_element(g2.begin() + 100, g2.end());
  EXPECT_GT(hi - lo, 100.0);
  EXPECT_GT(lo, 300.0);
  EXPECT_LT(hi, 560.0);
}

TEST(PaperCase3, LeansInwardOnTheStanceFoot) {
  const CaseRun r = run_example(3);
  const Trajectory& tr = r.tr();
  // skip the first 0.1 s: the ankle PD's opening jerk is too fast for differences at 0.01 s
  expect_newton_in_every_sample(tr, {"foot2"}, 0.5, 10);
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_LT(tr.at(last, "th1"), 0.0);
  EXPECT_LT(tr.at(last, "th2"), std::numbers::pi);
  EXPECT_LT(tr.at(last, "th3"), std::numbers::pi);
  // at rest, F2 balances the centrifugal force and G2 the weight
  const auto c = centres(tr, last);
  double centrifugal = 0.0;
  const double m[3] = {kP.m1, kP.m2, kP.m3};
  for (int b = 0; b < 3; ++b) centrifugal += m[b] * (kP.r + c[b].x());
  EXPECT_NEAR(tr.at(last, "foot2.shear"), -centrifugal, 1e-6 * kWeight);
  EXPECT_NEAR(tr.at(last, "foot2.normal"), kWeight, 1e-6 * kWeight);
  // moments about the foot at rest: gravity and centrifugal force at the centres of mass against
  // the ankle torque (clockwise-positive on the leg): sum m (g x + w^2 rho y) = -ankle2
  double moment = 0.0;
  for (int b = 0; b < 3; ++b) moment += m[b] * (kP.g * c[b].x() + (kP.r + c[b].x()) * c[b].y());
  EXPECT_NEAR(moment, -tr.at(last, "ankle2"), 1e-6 * kWeight);
  // a point foot cannot exert the ankle torque: the centre of pressure it implies sits at
  // -tau_a / G2 from the foot (tau_a clockwise-positive on the leg)
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    ASSERT_NEAR(tr.at(i, "cop_x"), -tr.at(i, "ankle2") / tr.at(i, "foot2.normal"), 1e-9);
  }
}

TEST(PaperCase3, CoActivationAloneCannotHoldTheStance) {
  // without the ankle PD the hip co-activation of the paper lets the body fall (and, the model
  // knowing no contact but the foot's, sink through the platform: the run may stop there)
  const CaseRun r = run_example(3, {"controller[1].kp=0", "controller[1].kd=0"}, false);
  const Trajectory& tr = r.tr();
  double largest = 0.0;
  for (double v : tr.series("th2")) largest = std::max(largest, std::abs(v - std::numbers::pi));
  EXPECT_GT(largest, 1.0);  // the stance leg tips over by more than a radian
}

// accelerations of (th1, th2, th3) of the single-support biped at (th, thd), the foot pinned at
// the origin: x, y follow from the foot constraint
Eigen::Vector3d single_support_accelerations(const System& system,
                                             const Eigen::Vector3d& th,
                                             const Eigen::Vector3d& thd) {
  Eigen::VectorXd q(6), qd(6);
  const double hx = -kP.l2 * std::sin(th[1]), hy = -kP.l2 * std::cos(th[1]);
  q << hx + kP.k1 * std::sin(th[0]), hy + kP.k1 * std::cos(th[0]), th[0], th[1], th[2], 0.0;
  const double hxd = -kP.l2 * std::cos(th[1]) * thd[1], hyd = kP.l2 * std::sin(th[1]) * thd[1];
  qd << hxd + kP.k1 * std::cos(th[0]) * thd[0], hyd - kP.k1 * std::sin(th[0]) * thd[0], thd[0],
      thd[1], thd[2], 1.0;
  Workspace ws = system.make_workspace();
  const Eigen::VectorXd x = system.make_state(q, qd);
  Eigen::VectorXd xdot(x.size());
  EXPECT_TRUE(system.derivative(0.0, x.data(), xdot.data(), ws));
  return xdot.segment<3>(5 + 2);
}

TEST(PaperCase3, CoActivationAloneMakesTheStanceASaddle) {
  // the paper's co-activation law alone (no ankle torque): find the equilibrium, linearise in the
  // minimal coordinates (th, thd) by differences of sepdyn's own dynamics, and look for an
  // eigenvalue with a positive real part
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case3.yaml",
                    {"controller[1].kp=0", "controller[1].kd=0"});
  const System& system = *f.scenario.system;
  Eigen::Vector3d th(0.0, std::numbers::pi, std::numbers::pi);
  const Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d a = single_support_accelerations(system, th, rest);
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = 1e-6 * Eigen::Vector3d::Unit(k);
      J.col(k) = (single_support_accelerations(system, th + e, rest) -
                  single_support_accelerations(system, th - e, rest)) /
                 2e-6;
    }
    th -= J.lu().solve(a);
  }
  ASSERT_LT(single_support_accelerations(system, th, rest).norm(), 1e-9);
  EXPECT_LT(th[0], 0.0);  // the equilibrium leans inward
  EXPECT_LT(th[1], std::numbers::pi);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.topRightCorner<3, 3>().setIdentity();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = 1e-6 * Eigen::Vector3d::Unit(k);
    A.block<3, 1>(3, k) = (single_support_accelerations(system, th + e, rest) -
                           single_support_accelerations(system, th - e, rest)) /
                          2e-6;
    A.block<3, 1>(3, 3 + k) = (single_support_accelerations(system, th, e) -
                               single_support_accelerations(system, th, -e)) /
                              2e-6;
  }
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>>(A).eigenvalues();
  double largest = -INFINITY;
  for (int i = 0; i < 6; ++i) largest = std::max(largest, eig[i].real());
  RecordProperty("largest_real_eigenvalue", std::to_string(largest));
  RecordProperty("equilibrium",
                 std::to_string(th[0]) + " " + std::to_string(th[1]) + " " + std::to_string(th[2]));
  EXPECT_GT(largest, 0.5);  // an unstable mode: the stance is a saddle, not a minimum
}

TEST(PaperCase4, FollowsTheDisturbanceOnOneFoot) {
  const CaseRun r = run_example(4);
  const Trajectory& tr = r.tr();
  expect_newton_in_every_sample(tr, {"foot2"}, 0.5, 10);
  const auto th1 = tr.series("th1");
  // periodic after the transient: the last two periods (2 s each) repeat
  const std::size_t n = th1.size();
  for (std::size_t i = n - 200; i < n; ++i) ASSERT_NEAR(th1[i], th1[i - 200], 1e-3);
  for (double g : tr.series("foot2.normal")) ASSERT_GT(g, 0.0);  // never unloads
}

}  // namespace
}  // namespace sepdyn
