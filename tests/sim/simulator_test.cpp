// A kept Simulator (what a sweep's worker holds): every run gives what a fresh simulate() gives,
// bit for bit, whatever ran on it before, with every integrator, through lift-off, flight,
// impact and re-stick, redundant contacts, delayed feedback and input breakpoints. And a system
// kept for a new start (build_scenario's second form) runs as one built afresh.

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {
namespace {

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + name;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// every sample, event and counter the same, to the bit
void expect_identical(const SimulationResult& a, const SimulationResult& b) {
  ASSERT_EQ(a.completed, b.completed) << a.error << " / " << b.error;
  ASSERT_EQ(a.error, b.error);
  ASSERT_EQ(a.trajectory.names(), b.trajectory.names());
  ASSERT_EQ(a.trajectory.num_rows(), b.trajectory.num_rows());
  std::size_t differing = 0;
  for (std::size_t r = 0; r < a.trajectory.num_rows(); ++r)
    for (std::size_t c = 0; c < a.trajectory.num_columns(); ++c)
      differing += !same_bits(a.trajectory.at(r, c), b.trajectory.at(r, c));
  EXPECT_EQ(differing, 0u);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_TRUE(same_bits(a.events[i].time, b.events[i].time)) << "event " << i;
    EXPECT_EQ(a.events[i].contact, b.events[i].contact);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
  }
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.rhs_evaluations, b.stats.rhs_evaluations);
  EXPECT_EQ(a.stats.error_test_failures, b.stats.error_test_failures);
  EXPECT_EQ(a.stats.model_evaluations, b.stats.model_evaluations);
}

struct Case {
  std::string file;
  std::vector<std::string> sets;   // the run compared
  std::vector<std::string> other;  // a different start, run on the Simulator first
};

std::vector<Case> cases() {
  std::vector<Case> out;
  // lift-off, flight, touchdown with impact, re-stick: every integrator
  for (const char* integrator :
       {"cvode-bdf", "cvode-adams", "arkode-erk", "rk4", "odeint-dopri5"}) {
    const std::string set = std::string("simulation.integrator=") + integrator;
    out.push_back(
        {"separation/hop.yaml", {set}, {set, "initial.project=true", "initial.qd.th1=0.3"}});
  }
  out.push_back({"bodies/stack.yaml", {}, {"initial.project=true", "initial.qd.x3=0.2"}});
  // delayed feedback: the history, and the breakpoints the delay carries forward
  for (const char* integrator : {"cvode-bdf", "arkode-erk"}) {
    const std::string set = std::string("simulation.integrator=") + integrator;
    out.push_back({"standing/delayed-pendulum.yaml",
                   {set, "simulation.end_time=4"},
                   {set, "simulation.end_time=4", "initial.q.th=0.03"}});
  }
  // BDF's input breakpoints (a braking ramp)
  out.push_back({"deck/bus-braking.yaml", {}, {"initial.qd.ankle=0.1"}});
  return out;
}

TEST(Simulator, EachRunEqualsAFreshRunWhateverRanBefore) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.file + " " + (c.sets.empty() ? "" : c.sets.front()));
    const ScenarioFile file = load_scenario(example(c.file), c.sets);
    const ScenarioFile other = load_scenario(example(c.file), c.other);
    const SimulationResult fresh = run(file.scenario);
    ASSERT_TRUE(fresh.completed) << fresh.error;
    ASSERT_GT(fresh.stats.steps, 0);

    Simulator simulator(*file.scenario.system);
    // the other start first, on this system (the same model, contacts and controller)
    const SimulationResult before =
        simulator.run(other.scenario.initial_state(), other.scenario.simulation);
    ASSERT_TRUE(before.completed) << before.error;
    expect_identical(simulator.run(file.scenario.initial_state(), file.scenario.simulation), fresh);
    // and again, after itself
    expect_identical(simulator.run(file.scenario.initial_state(), file.scenario.simulation), fresh);
    // ARKODE's reset is not a new integrator's (Integrator::resets_as_new): made for each run
    const bool arkode = file.scenario.simulation.integrator.kind == IntegratorKind::ArkodeErk;
    EXPECT_EQ(simulator.integrators_made(), arkode ? 3 : 1);
  }
}

TEST(Simulator, ASystemKeptForANewStartRunsAsOneBuiltAfresh) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.file + " " + (c.sets.empty() ? "" : c.sets.front()));
    const ScenarioFile first = load_scenario(example(c.file), c.sets);
    const ScenarioFile fresh = load_scenario(example(c.file), c.other);
    const ScenarioFile kept =
        build_scenario(load_scenario_spec(example(c.file), c.other), first.scenario.system);
    ASSERT_EQ(kept.scenario.system.get(), first.scenario.system.get());
    ASSERT_EQ(kept.scenario.q0.size(), fresh.scenario.q0.size());
    for (int k = 0; k < fresh.scenario.q0.size(); ++k) {
      EXPECT_TRUE(same_bits(kept.scenario.q0[k], fresh.scenario.q0[k])) << k;
      EXPECT_TRUE(same_bits(kept.scenario.qd0[k], fresh.scenario.qd0[k])) << k;
    }
    EXPECT_EQ(kept.resolved, fresh.resolved);
    expect_identical(run(kept.scenario), run(fresh.scenario));
  }
}

// docs/simulation.md's example, as written there
TEST(Simulator, TheDocsExampleGivesFreshRuns) {
  const std::string file = example("paper/case1.yaml");
  const ScenarioFile first = load_scenario(file, {"initial.project=true"});
  Simulator simulator(*first.scenario.system);
  std::vector<double> early;
  for (const char* rate : {"-0.2", "0.1", "0.3"}) {
    const ScenarioSpec spec =
        load_scenario_spec(file, {"initial.project=true", std::string("initial.qd.th1=") + rate});
    const ScenarioFile start = build_scenario(spec, first.scenario.system);
    SimulationResult r = simulator.run(start.scenario.initial_state(), start.scenario.simulation);
    const ScenarioFile alone =
        load_scenario(file, {"initial.project=true", std::string("initial.qd.th1=") + rate});
    expect_identical(r, run(alone.scenario));
    early.push_back(r.trajectory.at(1, "th1"));
  }
  // three different starts: the torso leaves each at its own rate
  EXPECT_LT(early[0], 0.0);
  EXPECT_LT(early[1], early[2]);
  EXPECT_EQ(simulator.integrators_made(), 1);
}

TEST(Simulator, NewIntegratorOptionsOrAFailedRunMakeANewIntegrator) {
  const ScenarioFile file = load_scenario(example("separation/hop.yaml"));
  Simulator simulator(*file.scenario.system);
  SimulationOptions options = file.scenario.simulation;
  options.end_time = 0.5;
  const Eigen::VectorXd x0 = file.scenario.initial_state();
  ASSERT_TRUE(simulator.run(x0, options).completed);
  options.integrator.relative_tolerance *= 10.0;
  ASSERT_TRUE(simulator.run(x0, options).completed);
  EXPECT_EQ(simulator.integrators_made(), 2);
  // a run that fails (too few steps allowed), and the next one is a fresh run's again
  SimulationOptions starved = options;
  starved.integrator.max_steps = 2;
  ASSERT_FALSE(simulator.run(x0, starved).completed);
  starved.integrator.max_steps = options.integrator.max_steps;
  expect_identical(simulator.run(x0, starved), simulate(*file.scenario.system, x0, options));
  EXPECT_EQ(simulator.integrators_made(), 4);
}

}  // namespace
}  // namespace sepdyn
