// The scenario spec stage: a spec edited in code builds the same system as the YAML edited by
// --set (bit for bit), the LQR feedback added to a spec gives the closed loop of the designed
// file, a spec builds any number of times, and what only the built model can reject is still
// located at its line.

#include <algorithm>
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/analysis/equilibrium.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/lqr.hpp"
#include "sepdyn/analysis/stability.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + name;
}

// the largest |a - b| over every sample of every column the two share
double largest_difference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.num_rows(), b.num_rows());
  double worst = 0.0;
  for (const std::string& column : a.names()) {
    if (std::find(b.names().begin(), b.names().end(), column) == b.names().end()) continue;
    const std::vector<double> x = a.series(column), y = b.series(column);
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]));
  }
  return worst;
}

TEST(ScenarioSpec, AnEditedSpecRunsAsTheSameEditMadeWithSet) {
  // paper case 1 with a servoed dynamic spin (Eq. 14): in code, and with --set
  ScenarioSpec spec = load_scenario_spec(example("paper/case1.yaml"));
  ASSERT_EQ(spec.base.size(), 1u);
  EXPECT_EQ(spec.base[0].axis, BaseAxis::Spin);
  spec.base[0].mode = BaseMode::Dynamic;
  spec.base[0].inertia = 100.0;
  spec.base[0].servo = {.gain = 1e6, .kp = 1.0, .ki = 0.0, .kd = 0.02};
  spec.simulation.end_time = 1.0;
  const SimulationResult edited = run(build_scenario(spec).scenario);
  const SimulationResult set =
      run(load_scenario(example("paper/case1.yaml"),
                        {"base.spin.mode=dynamic", "base.spin.inertia=100",
                         "base.spin.servo={gain: 1e6, kp: 1, kd: 0.02}", "simulation.end_time=1"})
              .scenario);
  ASSERT_TRUE(edited.completed) << edited.error;
  ASSERT_TRUE(set.completed) << set.error;
  EXPECT_EQ(largest_difference(edited.trajectory, set.trajectory), 0.0);
  // and the servo is really there: the platform's spin is no longer its profile's alone
  const SimulationResult prescribed =
      run(load_scenario(example("paper/case1.yaml"), {"simulation.end_time=1"}).scenario);
  EXPECT_GT(largest_difference(edited.trajectory, prescribed.trajectory), 0.0);
}

TEST(ScenarioSpec, BuildsAgainAndAgainFromOneRead) {
  const ScenarioSpec spec = load_scenario_spec(example("bodies/block-on-cart.yaml"));
  const ScenarioFile a = build_scenario(spec), b = build_scenario(spec);
  EXPECT_EQ(a.scenario.q0, b.scenario.q0);
  EXPECT_EQ(a.scenario.qd0, b.scenario.qd0);
  EXPECT_EQ(a.resolved, b.resolved);
  EXPECT_EQ(a.scenario.system->contacts().size(), spec.contacts.size());
}

TEST(ScenarioSpec, DesignedFeedbackOnTheSpecIsTheDesignedFilesClosedLoop) {
  // paper case 3 without its hip feedback: LQR on the hips, added to the spec and to the file
  const std::string file = example("paper/case3.yaml");
  const std::vector<std::string> sets = {"controller[1].kp=0", "controller[1].kd=0"};
  const ScenarioFile f = load_scenario(file, sets);
  const Equilibrium eq = find_equilibrium(f.scenario, 0.0);
  const Linearization lin = linearize(f.scenario, eq, 0.0);
  ASSERT_FALSE(assess(lin.eigenvalues).stable);
  const DesignedFeedback d = design_lqr(f.scenario, eq, lin, 1.0, 1e-4, {0, 1, 2});
  const Model& model = f.scenario.system->model();

  const ScenarioFile from_spec = build_scenario(
      with_linear_feedback(load_scenario_spec(file, sets), model, d.kp, d.kd, d.reference));
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const ScenarioFile from_file = parse_scenario(
      scenario_with_linear_feedback(text, sets, model, d.kp, d.kd, d.reference), file);
  EXPECT_EQ(from_spec.scenario.q0, from_file.scenario.q0);
  EXPECT_EQ(from_spec.scenario.q0.head(model.num_body_coordinates()),
            d.reference.head(model.num_body_coordinates()));

  const auto closed_loop = [](const Scenario& s) {
    return linearize(s, find_equilibrium(s, 0.0), 0.0).eigenvalues;
  };
  const Eigen::VectorXcd a = closed_loop(from_spec.scenario), b = closed_loop(from_file.scenario);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + a.cwiseAbs().maxCoeff()));
  EXPECT_TRUE(assess(a).stable);
}

TEST(ScenarioSpec, ANameOnlyTheModelKnowsIsRejectedAtItsLineWhenBuilt) {
  const std::string text =
      "model: {builtin: paper-biped}\n"
      "controller:\n"
      "  type: linear\n"
      "  gains:\n"
      "    - {actuator: u12, coordinate: th9, kp: 1}\n";
  const ScenarioSpec spec = read_scenario_spec(text, "s.yaml");  // the file alone is valid
  ASSERT_EQ(spec.controllers.size(), 1u);
  EXPECT_EQ(spec.controllers[0].gains[0].coordinate.name, "th9");
  EXPECT_THAT(
      [&] { build_scenario(spec); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("s.yaml:5: controller.gains[0].coordinate")));
  // an override's field is located at the argument
  const ScenarioSpec spinning =
      load_scenario_spec(example("paper/case1.yaml"), {"initial.q.beta=1"});
  EXPECT_THAT([&] { build_scenario(spinning); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("--set 'initial.q.beta=1': initial.q.beta = given: a base "
                            "coordinate starts on its profile")));
}

TEST(ScenarioSpec, AParsedTextBuildsAsParsingItAgainWould) {
  // a sweep's worker parses once and builds each run from a copy of the document
  std::ifstream in(example("paper/case1.yaml"));
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const ParsedScenario parsed(text, example("paper/case1.yaml"));
  for (const char* kp : {"controller.kp=300", "controller.kp=700"}) {
    const std::vector<std::string> sets = {kp, "simulation.end_time=1"};
    const ScenarioFile copy = parsed.build(sets),
                       fresh = parse_scenario(text, example("paper/case1.yaml"), sets);
    EXPECT_EQ(copy.resolved, fresh.resolved);
    EXPECT_EQ(largest_difference(run(copy.scenario).trajectory, run(fresh.scenario).trajectory),
              0.0);
  }
  // the overrides of one build do not stay in the document for the next
  EXPECT_EQ(parsed.build({}).resolved["controller"]["kp"], 400);
  // a rejected value is located at its line, or at the argument, as parse_scenario does
  const std::string bad =
      "model: {builtin: paper-biped}\n"
      "simulation:\n"
      "  rtol: -1\n";
  EXPECT_THAT([&] { ParsedScenario(bad, "s.yaml").build({}); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("s.yaml:3: simulation.rtol")));
  EXPECT_THAT([&] { parsed.build({"simulation.atol=0"}); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("--set 'simulation.atol=0': simulation.atol = 0")));
  // text that is not YAML: every build says so
  EXPECT_THAT([&] { ParsedScenario("a: [1,", "t.yaml").build({}); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("t.yaml")));
}

}  // namespace
}  // namespace sepdyn
