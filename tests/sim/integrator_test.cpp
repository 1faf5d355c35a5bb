// Integrators: agreement with a tight reference, RK4's fourth-order convergence, and a failed
// run that keeps what it recorded.

#include "sepdyn/sim/integrator.hpp"

#include <cmath>

#include "support/test_models.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

double final_th1(IntegratorKind kind, double rtol, double step = 1e-3) {
  Scenario s = paper_double_support_case(2);
  s.simulation.end_time = 2.0;
  s.simulation.output_interval = 0.05;
  s.simulation.integrator.kind = kind;
  s.simulation.integrator.relative_tolerance = rtol;
  s.simulation.integrator.absolute_tolerance = rtol * 1e-2;
  s.simulation.integrator.fixed_step = step;
  const SimulationResult r = run(s);
  EXPECT_TRUE(r.completed) << r.error;
  return r.trajectory.at(r.trajectory.num_rows() - 1, "th1");
}

TEST(Integrators, AllMethodsAgreeWithATightReference) {
  const double reference = final_th1(IntegratorKind::ArkodeErk, 1e-13);
  EXPECT_NEAR(final_th1(IntegratorKind::CvodeBdf, 1e-10), reference, 1e-7);
  EXPECT_NEAR(final_th1(IntegratorKind::CvodeAdams, 1e-10), reference, 1e-7);
  EXPECT_NEAR(final_th1(IntegratorKind::ArkodeErk, 1e-10), reference, 1e-7);
  EXPECT_NEAR(final_th1(IntegratorKind::Rk4, 0.0 + 1e-8, 1e-3), reference, 1e-7);
  EXPECT_NEAR(final_th1(IntegratorKind::OdeintDopri5, 1e-10), reference, 1e-7);
}

// Each table at tolerance 1e-10 on 4 s of case 2: every angle at every sample, against CVODE
// Adams at 1e-13 (an independent method). A Runge-Kutta table run below its order (as
// SUNDIALS 6.4 runs Verner 6(5) without the extra stage of first_same_as_last) misses this by
// an order of magnitude: its error estimate is the sixth-order pair's, its error the
// third-order one. Fehlberg's samples between its long steps come from a degree-5
// interpolant, so it is held to what that reaches.
TEST(Integrators, EveryExplicitTableMeetsItsAccuracyAtEverySample) {
  const auto run_with = [](IntegratorKind kind, ErkMethod method, double tolerance) {
    Scenario s = paper_double_support_case(2);
    s.simulation.end_time = 4.0;
    s.simulation.integrator.kind = kind;
    s.simulation.integrator.erk_method = method;
    s.simulation.integrator.relative_tolerance = tolerance;
    s.simulation.integrator.absolute_tolerance = tolerance;
    const SimulationResult r = run(s);
    EXPECT_TRUE(r.completed) << r.error;
    return r;
  };
  const SimulationResult reference =
      run_with(IntegratorKind::CvodeAdams, ErkMethod::Verner65, 1e-13);
  for (const auto& [method, accuracy] :
       {std::pair{ErkMethod::Verner65, 1e-9}, std::pair{ErkMethod::DormandPrince54, 1e-9},
        std::pair{ErkMethod::Fehlberg78, 1e-7}}) {
    const SimulationResult r = run_with(IntegratorKind::ArkodeErk, method, 1e-10);
    ASSERT_EQ(r.trajectory.num_rows(), reference.trajectory.num_rows()) << to_string(method);
    double error = 0.0;
    for (const char* c : {"th1", "th2", "th3"}) {
      for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i)
        error = std::max(error, std::abs(r.trajectory.at(i, c) - reference.trajectory.at(i, c)));
    }
    EXPECT_LT(error, accuracy) << to_string(method);
    EXPECT_GT(r.stats.steps, 0) << to_string(method);
  }
}

TEST(Integrators, Rk4ConvergesAtFourthOrder) {
  const double reference = final_th1(IntegratorKind::ArkodeErk, 1e-13);
  // steps that divide the output interval (0.05 s), so they are not shortened
  const double e1 = std::abs(final_th1(IntegratorKind::Rk4, 1e-8, 0.025) - reference);
  const double e2 = std::abs(final_th1(IntegratorKind::Rk4, 1e-8, 0.0125) - reference);
  ASSERT_GT(e2, 0.0);
  const double order = std::log2(e1 / e2);
  EXPECT_NEAR(order, 4.0, 0.5);
}

TEST(Integrators, OptionsAreValidated) {
  Scenario s = paper_double_support_case(1);
  IntegratorOptions o;
  o.relative_tolerance = -1.0;
  EXPECT_THAT([&] { make_integrator(*s.system, o); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("simulation.rtol = -1: must be finite and > 0")));
  EXPECT_THAT([] { integrator_from_string("euler", "simulation.integrator"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "simulation.integrator = 'euler': expected one of cvode-bdf, cvode-adams, "
                  "arkode-erk, rk4, odeint-dopri5")));
}

// A stop time within rounding past an output time (a delay's 3 x 0.2 = 0.6000000000000001
// against the output 0.6) is reached on the way to that output. The next output is then a
// step further on, not the stop time's state: each advance lands on its own target, and agrees
// with a run that had no stop time.
TEST(Integrators, AStopTimeJustPastAnOutputDoesNotAnswerTheNextOutput) {
  for (const IntegratorKind kind :
       {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk}) {
    Scenario s = paper_double_support_case(2);
    IntegratorOptions o;
    o.kind = kind;
    o.relative_tolerance = 1e-10;
    o.absolute_tolerance = 1e-12;
    const auto state_at = [&](bool with_stop_time, double output, double next) {
      auto integrator = make_integrator(*s.system, o);
      Eigen::VectorXd x = s.initial_state();
      integrator->reset(0.0, x);
      if (with_stop_time) integrator->set_stop_time(std::nextafter(output, 1.0));
      const AdvanceResult first = integrator->advance(output, x);
      EXPECT_EQ(first.time, output) << to_string(kind);
      const AdvanceResult second = integrator->advance(next, x);
      EXPECT_EQ(second.time, next) << to_string(kind);
      EXPECT_FALSE(second.event) << to_string(kind);
      return x;
    };
    const Eigen::VectorXd plain = state_at(false, 0.6, 0.61);
    const Eigen::VectorXd stopped = state_at(true, 0.6, 0.61);
    const Eigen::VectorXd at_output = state_at(false, 0.6, 0.6 + 1e-9);
    // (case 2 moves: 0.01 s later the state is far from the output's)
    EXPECT_GT((plain - at_output).norm(), 1e-4) << to_string(kind);
    EXPECT_LT((stopped - plain).norm(), 1e-8) << to_string(kind);
  }
}

// a controller that gives a non-finite torque after `from` (s)
class BreaksAfter final : public Controller {
 public:
  explicit BreaksAfter(double from) : from_(from) {}
  void compute(const ControlInput& in, VectorU& u) const override {
    u.setZero(in.model.num_actuators());
    if (in.time > from_) u[0] = std::numeric_limits<double>::quiet_NaN();
  }
  std::string describe() const override { return "broken"; }

 private:
  double from_;
};

// the paper biped in double support under a BreaksAfter(from), sampled every 0.1 s
SimulationResult run_breaking(IntegratorKind kind, double from, double end_time) {
  const PaperBipedParameters p;
  System system(paper_biped(p), paper_double_support(0.7), std::make_unique<BreaksAfter>(from));
  SimulationOptions o;
  o.end_time = end_time;
  o.output_interval = 0.1;
  o.integrator.kind = kind;
  return simulate(
      system, system.make_state(paper_double_support_pose(p, 0.7), Eigen::VectorXd::Zero(6)), o);
}

// An interrupt (a signal handler's flag) stops the run within the integrator's next step, not
// at the next output sample: with samples 5 s apart, the run flagged at its first sample ends
// long before the second, and keeps the first.
TEST(Simulation, AnInterruptStopsWithinTheNextStepNotAtTheNextSample) {
  for (const IntegratorKind kind :
       {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk,
        IntegratorKind::Rk4, IntegratorKind::OdeintDopri5}) {
    Scenario s = paper_double_support_case(2);
    s.simulation.end_time = 10.0;
    s.simulation.output_interval = 5.0;
    s.simulation.integrator.kind = kind;
    std::atomic<bool> flag{false};
    s.simulation.interrupt = &flag;
    int samples_seen = 0;
    s.simulation.on_sample = [&](const Trajectory& tr) {
      samples_seen = static_cast<int>(tr.num_rows());
      flag.store(true);
    };
    const SimulationResult r = run(s);
    EXPECT_TRUE(r.interrupted) << to_string(kind);
    EXPECT_FALSE(r.completed);
    EXPECT_THAT(r.error, ::testing::HasSubstr("interrupted at t = "));
    EXPECT_LT(r.failed_at, 0.1) << to_string(kind) << ": stopped at a sample, not a step";
    EXPECT_LE(r.stats.steps, 1) << to_string(kind);
    EXPECT_EQ(r.trajectory.num_rows(), 1u);
    EXPECT_EQ(samples_seen, 1) << "on_sample is called once per recorded sample";
  }
}

// on_sample sees every recorded sample once, in order, with the trajectory growing by one row.
TEST(Simulation, OnSampleSeesEveryRecordedSampleOnce) {
  Scenario s = paper_double_support_case(1);
  s.simulation.end_time = 1.0;
  s.simulation.output_interval = 0.1;
  std::vector<double> times;
  s.simulation.on_sample = [&](const Trajectory& tr) {
    EXPECT_EQ(tr.num_rows(), times.size() + 1);
    times.push_back(tr.at(tr.num_rows() - 1, 0));
  };
  const SimulationResult r = run(s);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_EQ(times.size(), r.trajectory.num_rows());
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(times[i], r.trajectory.at(i, 0));
}

TEST(Simulation, AFailedRunKeepsTheSamplesRecordedBeforeIt) {
  for (IntegratorKind kind : {IntegratorKind::CvodeBdf, IntegratorKind::ArkodeErk,
                              IntegratorKind::Rk4, IntegratorKind::OdeintDopri5}) {
    const SimulationResult r = run_breaking(kind, 0.5, 2.0);
    EXPECT_FALSE(r.completed) << to_string(kind);
    // t = 0 .. 0.4 at least (a method that steps past 0.5 to interpolate fails before 0.5)
    EXPECT_GE(r.trajectory.num_rows(), 5u) << to_string(kind);
    EXPECT_LE(r.trajectory.num_rows(), 7u) << to_string(kind);
    EXPECT_NEAR(r.failed_at, 0.5, 0.1) << to_string(kind);
    EXPECT_THAT(r.error, ::testing::HasSubstr("non-finite")) << to_string(kind);
  }
}

// a start the dynamics cannot be evaluated at fails the run with a message, for every method
// (Odeint's first-step estimate evaluates there before any step)
TEST(Simulation, AStartThatCannotBeEvaluatedFailsTheRunNamingWhy) {
  for (IntegratorKind kind :
       {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk,
        IntegratorKind::Rk4, IntegratorKind::OdeintDopri5}) {
    const SimulationResult r = run_breaking(kind, -1.0, 1.0);
    EXPECT_FALSE(r.completed) << to_string(kind);
    EXPECT_EQ(r.failed_at, 0.0) << to_string(kind);
    EXPECT_THAT(r.error, ::testing::HasSubstr("at t = 0")) << to_string(kind);
  }
}

TEST(Simulation, MaxStepsBoundsTheStepsBetweenTwoOutputs) {
  for (IntegratorKind kind :
       {IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk, IntegratorKind::OdeintDopri5}) {
    Scenario s = paper_double_support_case(2);
    s.simulation.end_time = 2.0;
    s.simulation.output_interval = 1.0;
    s.simulation.integrator.kind = kind;
    s.simulation.integrator.relative_tolerance = s.simulation.integrator.absolute_tolerance = 1e-10;
    s.simulation.integrator.max_steps = 5;
    const SimulationResult r = run(s);
    EXPECT_FALSE(r.completed) << to_string(kind);
    EXPECT_EQ(r.trajectory.num_rows(), 1u) << to_string(kind);  // the start only
    EXPECT_THAT(r.error, ::testing::HasSubstr("more than 5 steps before t = 1")) << to_string(kind);
    EXPECT_THAT(r.error, ::testing::HasSubstr("simulation.max_steps")) << to_string(kind);
    EXPECT_LT(r.stats.steps, 10) << to_string(kind);
    // the same run with room enough completes
    s.simulation.integrator.max_steps = 100000;
    EXPECT_TRUE(run(s).completed) << to_string(kind);
  }
}

// a sample reuses the integrator's evaluation at its output time (the event functions'):
// every recorded column equals a fresh evaluation of the recorded state
TEST(Simulation, ASampleThatReusesAnEvaluationEqualsAFreshOne) {
  for (IntegratorKind kind : {IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk,
                              IntegratorKind::Rk4, IntegratorKind::OdeintDopri5}) {
    Scenario s = paper_double_support_case(2);
    s.simulation.end_time = 1.0;
    s.simulation.output_interval = 0.05;
    s.simulation.integrator.kind = kind;
    const SimulationResult r = run(s);
    ASSERT_TRUE(r.completed) << r.error;
    const System& system = *s.system;
    const Trajectory& t = r.trajectory;
    Workspace ws = system.make_workspace();
    Trajectory fresh = make_trajectory(system);
    for (std::size_t i = 0; i < t.num_rows(); ++i) {
      Eigen::VectorXd q(system.model().num_coordinates()), qd(q.size());
      for (int k = 0; k < q.size(); ++k) {
        const std::string& name = system.model().coordinates()[k].name;
        q[k] = t.at(i, name);
        qd[k] = t.at(i, name + "d");
      }
      record_sample(system, t.at(i, "time"), system.make_state(q, qd), ws, fresh);
      for (std::size_t c = 0; c < t.num_columns(); ++c) {
        EXPECT_NEAR(fresh.at(i, c), t.at(i, c), 1e-12 * std::max(1.0, std::abs(t.at(i, c))))
            << to_string(kind) << ": " << t.names()[c] << " at t = " << t.at(i, "time");
      }
    }
  }
}

// a run asked for some columns computes their groups and every cheap column, to the bit, and
// leaves the other costly groups NaN
TEST(Simulation, ARunComputesTheColumnsItIsAskedFor) {
  Scenario s = paper_double_support_case(1);  // spinning: every group has columns
  s.simulation.end_time = 0.5;
  s.simulation.output_interval = 0.05;
  const SimulationResult whole = run(s);
  ASSERT_TRUE(whole.completed) << whole.error;
  const Trajectory& all = whole.trajectory;
  const std::vector<std::string> balance = {"com_along", "xcom", "margin_of_stability",
                                            "tipping_ratio", "tipping_margin"};
  const std::vector<std::string> lateral = {"foot2.lateral", "foot3.lateral", "lateral_load",
                                            "lateral_moment_radial", "lateral_moment_yaw"};
  for (const std::vector<std::string>& asked :
       std::vector<std::vector<std::string>>{{"foot2.normal"}, {"xcom"}, {"lateral_load"}}) {
    s.simulation.columns = asked;
    const SimulationResult some = run(s);
    ASSERT_TRUE(some.completed) << some.error;
    const Trajectory& t = some.trajectory;
    ASSERT_EQ(t.num_rows(), all.num_rows());
    ASSERT_EQ(t.names(), all.names());
    const auto in = [](const std::vector<std::string>& group, const std::string& name) {
      return std::find(group.begin(), group.end(), name) != group.end();
    };
    for (std::size_t c = 0; c < t.num_columns(); ++c) {
      const std::string& name = t.names()[c];
      const bool left_out = (in(balance, name) && asked[0] != "xcom") ||
                            (in(lateral, name) && asked[0] != "lateral_load") ||
                            name == "base.beta.drive";
      for (std::size_t i = 0; i < t.num_rows(); ++i) {
        if (left_out) {
          EXPECT_TRUE(std::isnan(t.at(i, c))) << asked[0] << ": " << name;
        } else if (!std::isnan(all.at(i, c))) {
          EXPECT_EQ(t.at(i, c), all.at(i, c)) << asked[0] << ": " << name;
        }
      }
    }
  }
  s.simulation.columns = {"foot2.norma"};
  EXPECT_THAT([&] { run(s); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("'foot2.norma'")));
}

// Counts its calls: System::derivative calls the controller exactly once per evaluation.
class CountingController final : public Controller {
 public:
  explicit CountingController(const Controller& inner) : inner_(inner) {}
  void compute(const ControlInput& in, VectorU& u) const override {
    ++calls;
    inner_.compute(in, u);
  }
  std::string describe() const override { return "counting " + inner_.describe(); }
  mutable long calls = 0;

 private:
  const Controller& inner_;
};

// stats.model_evaluations is every evaluation the run made (the solver's right-hand sides, its
// event checks, the samples, the mode switches), for every integrator: on the first 0.5 s of
// the hop example, in which both feet lift off and touch down again
TEST(Integrators, ModelEvaluationsCountEveryEvaluationOfTheRun) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/hop.yaml");
  const Scenario& base = file.scenario;
  for (IntegratorKind kind :
       {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams, IntegratorKind::ArkodeErk,
        IntegratorKind::Rk4, IntegratorKind::OdeintDopri5}) {
    auto counter = std::make_unique<CountingController>(base.system->controller());
    const CountingController& count = *counter;
    std::vector<ContactSpec> contacts;
    for (const Contact& c : base.system->contacts()) contacts.push_back(c.spec);
    const System system(base.system->model(), contacts, std::move(counter), base.system->options());
    SimulationOptions options = base.simulation;
    options.end_time = 0.5;
    options.integrator.kind = kind;
    options.integrator.fixed_step = 1e-4;
    const SimulationResult r = simulate(system, system.make_state(base.q0, base.qd0), options);
    ASSERT_TRUE(r.completed) << to_string(kind) << ": " << r.error;
    EXPECT_GE(r.events.size(), 4u) << to_string(kind);  // two lift-offs, two touchdowns
    EXPECT_EQ(r.stats.model_evaluations, count.calls) << to_string(kind);
    EXPECT_GT(r.stats.model_evaluations, static_cast<long>(r.trajectory.num_rows()))
        << to_string(kind);
  }
}

}  // namespace
}  // namespace sepdyn
