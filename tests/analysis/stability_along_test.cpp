// Stability along a parameter, against the inverted pendulum's closed form: under ankle PD the
// linearisation is J thdd + kd thd + (kp - m g h) th = 0, so the upright stance diverges below
// kp = m g h and flutters at kd = 0 with w = sqrt((kp - m g h) / J).

#include "sepdyn/analysis/stability_along.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/analysis_json.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kMass = 75.0, kHeight = 0.83, kJ = 66.0, kG = 9.81, kKp = 943.9;
const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/analysis/inverted-pendulum.yaml";

ScenarioAt along(const std::string& path, std::vector<std::string> sets = {}) {
  return [path, sets](double value) {
    std::vector<std::string> with = sets;
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    with.push_back(path + "=" + text);
    return load_scenario(kFile, with).scenario;
  };
}

TEST(StabilityAlong, TheProportionalGainDivergesBelowMgh) {
  const ParameterAxis axis = parse_parameter_axis("--along", "controller.gains[0].kp=0:1000:11");
  const StabilityAlong a = stability_along(along(axis.path), axis, 0.0);
  ASSERT_EQ(a.crossings.size(), 1u);
  EXPECT_EQ(a.crossings[0].kind, "divergence");
  EXPECT_TRUE(a.crossings[0].stabilising);
  EXPECT_NEAR(a.crossings[0].value, kMass * kG * kHeight, 1e-6 * kMass * kG * kHeight);
  // every sample's eigenvalues are the quadratic's roots
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    const double kd = 313.5, k = a.values[i] - kMass * kG * kHeight;
    const double disc = kd * kd - 4 * kJ * k;
    const double leading = disc >= 0 ? (-kd + std::sqrt(disc)) / (2 * kJ) : -kd / (2 * kJ);
    EXPECT_NEAR(a.leading_real_part[i], leading, 1e-6 * (1 + std::abs(leading))) << a.values[i];
  }
}

// continuation: started off the upright stance at kp = 0 (where the upright is the only
// equilibrium near it), the search follows the upright branch, not the tilted equilibria
// kp th = m g h sin(th) that appear just below m g h
TEST(StabilityAlong, ContinuationFollowsTheUprightBranchFromATiltedStart) {
  const ParameterAxis axis = parse_parameter_axis("--along", "controller.gains[0].kp=0:1000:11");
  const StabilityAlong a = stability_along(along(axis.path, {"initial.q.th=0.05"}), axis, 0.0);
  ASSERT_EQ(a.crossings.size(), 1u);
  EXPECT_NEAR(a.crossings[0].value, kMass * kG * kHeight, 1e-6 * kMass * kG * kHeight);
}

TEST(StabilityAlong, TheDerivativeGainFluttersAtZeroWithTheUndampedFrequency) {
  const ParameterAxis axis = parse_parameter_axis("--along", "controller.gains[0].kd=-50:50:10");
  const StabilityAlong a = stability_along(along(axis.path), axis, 0.0);
  ASSERT_EQ(a.crossings.size(), 1u);
  EXPECT_EQ(a.crossings[0].kind, "flutter");
  EXPECT_TRUE(a.crossings[0].stabilising);
  EXPECT_NEAR(a.crossings[0].value, 0.0, 1e-6);
  const double w = std::sqrt((kKp - kMass * kG * kHeight) / kJ);
  EXPECT_NEAR(a.crossings[0].frequency, w, 1e-6 * w);
  const nlohmann::json j = stability_along_json(a);
  EXPECT_EQ(j["crossings"][0]["kind"], "flutter");
  EXPECT_EQ(j["values"].size(), 10u);
}

// the example's simulation: 5 % above m g h the stance recovers from 0.05 rad, 5 % below it falls
TEST(StabilityAlong, TheSimulationRecoversAboveTheCriticalGainAndFallsBelowIt) {
  for (const double factor : {1.05, 0.95}) {
    char kp[64];
    std::snprintf(kp, sizeof kp, "controller.gains[0].kp=%.17g", factor * kMass * kG * kHeight);
    const ScenarioFile f =
        load_scenario(kFile, {kp, "initial.q.th=0.05", "simulation.end_time=20"});
    const SimulationResult r = run(f.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const double last = r.trajectory.at(r.trajectory.num_rows() - 1, "th");
    if (factor > 1)
      EXPECT_LT(std::abs(last), 0.01) << "recovers";
    else
      EXPECT_GT(std::abs(last), 0.1) << "falls";
  }
}

TEST(StabilityAlong, BadAxesNameTheOptionAndTheRule) {
  for (const char* bad : {"controller.kp", "=0:1:3", "kp=0:1", "kp=a:1:3", "kp=0:1:x"})
    EXPECT_THAT([&] { parse_parameter_axis("--along", bad); },
                ThrowsMessage<InputError>(HasSubstr("expected PATH=FROM:TO:COUNT")))
        << bad;
  EXPECT_THAT([] { parse_parameter_axis("--along", "kp=1:0:3"); },
              ThrowsMessage<InputError>(HasSubstr("not reversed (FROM < TO)")));
  EXPECT_THAT([] { parse_parameter_axis("--along", "kp=0:1:1"); },
              ThrowsMessage<InputError>(HasSubstr("COUNT must be in [2, 100000]")));
}

}  // namespace
}  // namespace sepdyn
