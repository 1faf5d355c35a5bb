// Delay-differential simulation: the delayed inverted pendulum against an independent
// method-of-steps integration, the history's interpolation, the behaviour either side of the
// delay margin, the work-energy balance, and the refusal of bad delays.

#include <algorithm>
#include <cmath>

#include "support/delayed_rhs.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/state_history.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kMass = 75.0, kHeight = 0.83, kJ = 66.0, kG = 9.81;
constexpr double kKp = 943.9, kKd = 313.5;
constexpr double kMgh = kMass * kG * kHeight;
const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/delayed-pendulum.yaml";

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// J thdd = m g h sin th - KP th(t - tau) - KD thd(t - tau), the start held before 0, by RK4
// with a step far below the run's and the delayed values linearly interpolated on its grid
std::vector<double> reference(double tau, double th0, double end, double h, double every) {
  const auto steps = static_cast<long>(std::llround(end / h));
  std::vector<double> th(static_cast<std::size_t>(steps + 1)), w(th.size());
  th[0] = th0;
  w[0] = 0.0;
  auto past = [&](double s, double& a, double& b) {
    if (s <= 0.0) {
      a = th0;
      b = 0.0;
      return;
    }
    const double k = s / h;
    const auto i = static_cast<std::size_t>(std::floor(k));
    const double f = k - static_cast<double>(i);
    a = th[i] + f * (th[i + 1] - th[i]);
    b = w[i] + f * (w[i + 1] - w[i]);
  };
  auto accel = [&](double t, double a) {
    double d, dd;
    past(t - tau, d, dd);
    return (kMgh * std::sin(a) - kKp * d - kKd * dd) / kJ;
  };
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h, a = th[n], b = w[n];
    const double k1a = b, k1b = accel(t, a);
    const double k2a = b + 0.5 * h * k1b, k2b = accel(t + 0.5 * h, a + 0.5 * h * k1a);
    const double k3a = b + 0.5 * h * k2b, k3b = accel(t + 0.5 * h, a + 0.5 * h * k2a);
    const double k4a = b + h * k3b, k4b = accel(t + h, a + h * k3a);
    th[n + 1] = a + h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    w[n + 1] = b + h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
  }
  std::vector<double> samples;
  const auto stride = static_cast<long>(std::llround(every / h));
  for (long n = 0; n <= steps; n += stride) samples.push_back(th[static_cast<std::size_t>(n)]);
  return samples;
}

TEST(DelayedSimulation, AgreesWithAMethodOfStepsIntegration) {
  const std::vector<double> expected = reference(0.2, 0.02, 5.0, 1e-5, 0.01);
  // BDF with the unit-scaled Jacobian stops at every discontinuity the delay carries forward;
  // the third, 3 x 0.2 = 0.6000000000000001, lies within rounding past the output time 0.6
  const std::vector<std::vector<std::string>> solvers = {
      {"simulation.integrator=cvode-bdf"},
      {"simulation.integrator=cvode-bdf", "simulation.jacobian=unit-scaled"},
      {"simulation.integrator=cvode-adams"},
      {"simulation.integrator=arkode-erk"},
      {"simulation.integrator=rk4"}};
  for (const std::vector<std::string>& solver : solvers) {
    std::vector<std::string> sets = solver;
    sets.push_back("simulation.end_time=5");
    const std::string integrator = solver.back();
    const ScenarioFile f = load_scenario(kFile, sets);
    const SimulationResult r = run(f.scenario);
    ASSERT_TRUE(r.completed) << integrator << ": " << r.error;
    const Trajectory& tr = r.trajectory;
    ASSERT_EQ(tr.num_rows(), expected.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i)
      worst = std::max(worst, std::abs(tr.at(i, "th") - expected[i]));
    EXPECT_LT(worst, 1e-8) << integrator;  // of a 0.02 rad sway, at rtol 1e-8
    // the torque at t reads the sway 0.2 s before: before 0.2 s, the start held
    EXPECT_NEAR(tr.at(10, "ankle"), -kKp * 0.02, 1e-9) << integrator;
    EXPECT_NEAR(tr.at(30, "ankle"), -kKp * tr.at(10, "th") - kKd * tr.at(10, "thd"), 1e-6)
        << integrator;
  }
}

// the actuator's work and the change of energy balance under delayed feedback too
TEST(DelayedSimulation, TheWorkEnergyAccountCloses) {
  const SimulationResult r = run(load_scenario(kFile, {}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  double worst = 0.0, work = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    worst = std::max(worst, std::abs(tr.at(i, "energy_residual")));
    work = std::max(work, std::abs(tr.at(i, "work_actuators")));
  }
  EXPECT_GT(work, 0.05);
  EXPECT_LT(worst, 1e-6 * work);
}

// 5 % inside the margin the sway dies out; 5 % beyond it grows
TEST(DelayedSimulation, SettlesInsideTheMarginAndDivergesBeyond) {
  const double margin = 0.242206;  // tests/standing/delay_margin_test.cpp's closed form
  auto sway = [&](double tau, double from, double to) {
    const ScenarioFile f = load_scenario(
        kFile, {"controller.delay=" + number(tau), "simulation.end_time=60", "initial.q.th=0.002"});
    const SimulationResult r = run(f.scenario);
    EXPECT_TRUE(r.completed) << r.error;
    double peak = 0.0;
    for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i) {
      const double t = r.trajectory.at(i, "time");
      if (t >= from && t <= to) peak = std::max(peak, std::abs(r.trajectory.at(i, "th")));
    }
    return peak;
  };
  EXPECT_LT(sway(0.95 * margin, 50, 60), 0.1 * sway(0.95 * margin, 0, 10));
  EXPECT_GT(sway(1.05 * margin, 50, 60), 10.0 * sway(1.05 * margin, 0, 10));
}

// between recorded steps the history is the cubic Hermite interpolant: exact for a cubic q(t)
TEST(StateHistory, InterpolatesACubicExactly) {
  const ScenarioFile f = load_scenario(kFile, {});
  const System& system = *f.scenario.system;
  StateHistory history(system, 10.0);
  auto q = [](double t) { return 0.1 + 0.3 * t - 0.2 * t * t + 0.05 * t * t * t; };
  auto qd = [](double t) { return 0.3 - 0.4 * t + 0.15 * t * t; };
  auto qdd = [](double t) { return -0.4 + 0.3 * t; };
  double x[2] = {q(0), qd(0)};
  history.start(0.0, x);
  for (double t : {0.0, 0.13, 0.4, 0.41, 0.9, 1.5}) {
    x[0] = q(t);
    x[1] = qd(t);
    const double xdot[2] = {qd(t), qdd(t)};
    history.record(t, x, xdot);
  }
  VectorN a, b;
  for (double s : {0.01, 0.2, 0.405, 0.7, 1.2, 1.5}) {
    history.at(2.0, s, a, b);
    EXPECT_NEAR(a[0], q(s), 1e-14) << s;
    EXPECT_NEAR(b[0], qd(s), 1e-14) << s;
  }
  history.at(2.0, -0.5, a, b);  // before the start: the start held
  EXPECT_EQ(a[0], q(0));
  EXPECT_EQ(b[0], qd(0));
}

// the delayed right-hand side reads the history without allocating, and recording a step
// reuses the ring once it has grown to the horizon's steps
TEST(DelayedSimulation, TheDelayedRightHandSideAllocatesNothing) {
  const ScenarioFile f = load_scenario(kFile, {});
  const System& system = *f.scenario.system;
  // the file's state: th, thd and the work-energy account
  const Eigen::VectorXd x =
      system.make_state(Eigen::VectorXd::Constant(1, 0.02), Eigen::VectorXd::Zero(1));
  std::size_t kept = 0;
  EXPECT_EQ(test::delayed_rhs_allocations(system, x, 0.4, 199, &kept), 0);
  EXPECT_LE(kept, 42u);  // the 0.4 s horizon of 0.01 s steps, and one before
}

// An initial history given as a function: th(s) = A sin(w s) before the start. Without gravity,
// on [0, tau] the torque reads only that past, u(t) = -KP A sin(w (t - tau)) - KD A w cos(w
// (t - tau)), so J th'' = u integrates in closed form (the method of steps' first interval).
TEST(DelayedSimulation, AnInitialHistoryFunctionDrivesTheFirstDelayInClosedForm) {
  constexpr double kA = 0.03, kW = 2.0, kTau = 0.2;
  const ScenarioFile f = load_scenario(
      kFile, {"model.gravity=0", "initial.q.th=0", "initial.qd.th=" + number(kA * kW),
              "initial.history.th.type=sine", "initial.history.th.amplitude=" + number(kA),
              "initial.history.th.angular_frequency=" + number(kW), "simulation.end_time=1",
              "simulation.output_interval=0.01"});
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const auto closed_form = [&](double t) {
    const double c = std::cos(kW * kTau), sn = std::sin(kW * kTau);
    const double sin_part = c * t / kW - (std::sin(kW * (t - kTau)) + sn) / (kW * kW);
    const double cos_part = (c - std::cos(kW * (t - kTau))) / (kW * kW) + sn * t / kW;
    return kA * kW * t - (kKp * kA / kJ) * sin_part - (kKd * kA * kW / kJ) * cos_part;
  };
  double worst = 0.0;
  int checked = 0;
  for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i) {
    const double t = r.trajectory.at(i, "time");
    if (t > kTau + 1e-12) break;
    worst = std::max(worst, std::abs(r.trajectory.at(i, "th") - closed_form(t)));
    ++checked;
  }
  EXPECT_EQ(checked, 21);
  EXPECT_LT(worst, 1e-8) << "the past before the start is the function, not the start held";
  // held constant instead, the first delay's torque is KP times the start: another motion
  const SimulationResult held =
      run(load_scenario(kFile, {"model.gravity=0", "initial.q.th=0",
                                "initial.qd.th=" + number(kA * kW), "simulation.end_time=1"})
              .scenario);
  EXPECT_GT(std::abs(held.trajectory.at(20, "th") - r.trajectory.at(20, "th")), 1e-4);
}

TEST(DelayedSimulation, AnInitialHistoryNeedsADelayAndABodyCoordinate) {
  EXPECT_THAT(
      [] {
        load_scenario(kFile, {"controller.delay=0", "initial.history.th.type=constant"});
      },
      ThrowsMessage<InputError>(HasSubstr("initial.history")));
  EXPECT_THAT([] { load_scenario(kFile, {"initial.history.nothing.type=constant"}); },
              ThrowsMessage<InputError>(HasSubstr("nothing")));
}

TEST(DelayedSimulation, RefusesBadDelays) {
  EXPECT_THAT([] { load_scenario(kFile, {"controller.delay=-0.1"}); },
              ThrowsMessage<InputError>(HasSubstr("controller.delay")));
  EXPECT_THAT([] { load_scenario(kFile, {"controller.delay=.nan"}); },
              ThrowsMessage<InputError>(HasSubstr("controller.delay")));
  EXPECT_THAT([] { load_scenario(kFile, {"controller.delay=30"}); },
              ThrowsMessage<InputError>(HasSubstr("shorter than the run")));
  // Odeint's dense output has no derivative for the history: refused by name, not run wrong
  EXPECT_THAT([] { load_scenario(kFile, {"simulation.integrator=odeint-dopri5"}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("simulation.integrator = 'odeint-dopri5'"),
                                              HasSubstr("delayed feedback"))));
}

// A delayed controller steps one solver step at a time to keep its history; a step that ends at
// a root beyond the next output time must still give that output first (the run used to ask
// the solver for a time behind the event it had handled, and fail). A soft, delayed ankle PD
// lets a rigid person on finite feet lean back until the toe lifts, between two samples.
TEST(DelayedSimulation, AnEventBetweenSamplesComesAfterTheSampleBeforeIt) {
  const std::string text = R"(
model:
  gravity: 9.81
  bodies:
    - {name: foot, mass: 1, inertia: 0.005, com: [0.05, 0.03]}
    - {name: body, mass: 74, inertia: 74 * 0.3^2, com: [0, 0.9]}
  joints:
    - {type: floating, child: foot, coordinates: [xf, yf, thf]}
    - {type: revolute, parent: foot, child: body, parent_point: [0, 0.08], coordinate: ankle,
       reference: relative}
  points:
    - {name: heel, body: foot, at: [-0.06, 0]}
    - {name: toe, body: foot, at: [0.20, 0]}
  actuators: [{name: ankle_torque, body: body, reaction: foot}]
contacts:
  - {name: heel, point: heel, at: [-0.06, 0], friction_static: 1}
  - {name: toe, point: toe, at: [0.20, 0], friction_static: 1}
controller:
  type: linear
  delay: 0.1
  gains: [{actuator: ankle_torque, coordinate: ankle, kp: 600, kd: 300}]
initial:
  q: {ankle: 0.02}
simulation:
  end_time: 6.0
  rtol: 1e-10
  atol: 1e-12
)";
  double first = 0.0;
  for (const char* interval : {"0.001", "0.01", "0.0137"}) {
    const ScenarioFile f =
        parse_scenario(text, "<toe-lift>", {std::string("simulation.output_interval=") + interval});
    const SimulationResult r = run(f.scenario);
    ASSERT_TRUE(r.completed) << interval << ": " << r.error;
    ASSERT_FALSE(r.events.empty()) << interval;
    EXPECT_EQ(r.events.front().contact, "toe");
    EXPECT_EQ(r.events.front().kind, EventKind::LiftOff);
    // the event is the physics', not the sampling's (which moves the solver's first step after
    // each restart, within the tolerances)
    if (first == 0.0) first = r.events.front().time;
    EXPECT_NEAR(r.events.front().time, first, 1e-7) << interval;
    // every sample in order, the last at the end
    const Trajectory& tr = r.trajectory;
    for (std::size_t i = 1; i < tr.num_rows(); ++i)
      ASSERT_GT(tr.at(i, "time"), tr.at(i - 1, "time")) << interval;
    EXPECT_DOUBLE_EQ(tr.at(tr.num_rows() - 1, "time"), 6.0);
  }
}

}  // namespace
}  // namespace sepdyn
