// Feet of finite length: a rigid stance on a heel and a toe contact, on a platform tilting
// toes-down quasi-statically (examples/standing/foot-tip.yaml). Statically the centre of pressure
// is where the line of gravity through the centre of mass meets the sole, and the heel lifts when
// that reaches the toe. The ankle PD is stiff but not rigid: the body leans d ahead of the foot,
// with kp d = m_b g h_b sin(alpha + d), which the prediction includes.

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kFootMass = 1.0, kBodyMass = 74.0, kG = 9.81, kBodyCom = 0.9, kKp = 1e6;
constexpr double kAnkle = 0.08, kToe = 0.20, kHeel = -0.06, kRate = 0.01;
const std::string kFile = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/foot-tip.yaml";

// the static centre of pressure at tilt alpha, along the platform from below the ankle
double static_cop(double alpha) {
  double lean = 0.0;
  for (int i = 0; i < 100; ++i) lean = kBodyMass * kG * kBodyCom * std::sin(alpha + lean) / kKp;
  const double m = kFootMass + kBodyMass;
  const double x = (kFootMass * 0.05 + kBodyMass * kBodyCom * std::sin(lean)) / m;
  const double y = (kFootMass * 0.03 + kBodyMass * (kAnkle + kBodyCom * std::cos(lean))) / m;
  return x + y * std::tan(alpha);
}

TEST(FiniteFoot, TipsOntoItsToeWhereTheStaticCentreOfPressureReachesIt) {
  double alpha = 0.2;  // the tilt where static_cop(alpha) = toe, by the secant method
  double a0 = 0.19, f0 = static_cop(a0) - kToe;
  for (int i = 0; i < 50; ++i) {
    const double f = static_cop(alpha) - kToe;
    if (f == f0) break;
    const double next = alpha - f * (alpha - a0) / (f - f0);
    a0 = alpha;
    f0 = f;
    alpha = next;
  }
  EXPECT_NEAR(alpha, 0.2031, 1e-4);

  const SimulationResult r = run(load_scenario(kFile, {}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const ContactEvent* lift = nullptr;
  for (const ContactEvent& e : r.events) {
    if (e.contact == "heel" && e.to == ContactMode::Separated) {
      lift = &e;
      break;
    }
  }
  ASSERT_NE(lift, nullptr);
  EXPECT_NEAR(kRate * lift->time, alpha, 2e-5);  // quasi-static: 1e-4 of the tilt
  for (const ContactEvent& e : r.events) EXPECT_NE(e.contact, "toe");  // the toe holds

  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time");
    if (t > 0.99 * lift->time) break;
    if (t < 0.5) continue;  // the stiff ankle's start-up transient (120 rad/s, damped)
    const double cop = tr.at(i, "foot.cop");
    EXPECT_NEAR(cop, static_cop(kRate * t), 1e-5) << t;
    // the margin is to the nearer end of the foot; the extrapolated centre of mass, at rest,
    // is the foot of the line of gravity: the static centre of pressure
    EXPECT_NEAR(tr.at(i, "foot.cop_margin"), std::min(cop - kHeel, kToe - cop), 1e-8) << t;
    EXPECT_NEAR(tr.at(i, "xcom"), cop, 1e-5) << t;
    EXPECT_NEAR(tr.at(i, "margin_of_stability"), tr.at(i, "foot.cop_margin"), 1e-5) << t;
  }
  // tipping: the extrapolated centre of mass leaves the base of support (the toe alone)
  EXPECT_LT(tr.at(tr.num_rows() - 1, "margin_of_stability"), -0.01);
}

// on a level, still platform the extrapolated centre of mass is x + v / sqrt(g / l) (Hof): a
// soft ankle lets the body sway on the planted foot; v by central differences of com_x
TEST(FiniteFoot, TheExtrapolatedCentreOfMassOfASwayingBody) {
  const ScenarioFile f =
      load_scenario(kFile, {"base.tilt.profile.rate=0", "simulation.end_time=2",
                            "simulation.output_interval=1e-3", "controller.gains[0].kp=800",
                            "controller.gains[0].kd=100", "initial.qd.ankle=0.05"});
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty());  // the foot stays planted
  const Trajectory& tr = r.trajectory;
  double swing = 0.0;
  for (std::size_t i = 1; i + 1 < tr.num_rows(); i += 10) {
    const double x = tr.at(i, "com_x"), y = tr.at(i, "com_y");
    const double v = (tr.at(i + 1, "com_x") - tr.at(i - 1, "com_x")) / 2e-3;
    swing = std::max(swing, std::abs(v / std::sqrt(kG / y)));
    EXPECT_NEAR(tr.at(i, "xcom"), x + v / std::sqrt(kG / y), 1e-7) << tr.at(i, "time");
  }
  EXPECT_GT(swing, 1e-3);  // the velocity term matters
}

}  // namespace
}  // namespace sepdyn
