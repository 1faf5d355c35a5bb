// Balance strategies (examples/standing/strategy-*.yaml) and summary.json's measure of them
// (io/strategy.hpp).

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/strategy.hpp"

namespace sepdyn {
namespace {

nlohmann::json strategy_of(const std::string& name) {
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/" + name + ".yaml");
  const SimulationResult r = run(f.scenario);
  EXPECT_TRUE(r.completed) << name << ": " << r.error;
  EXPECT_TRUE(r.events.empty()) << name << ": the feet stay flat";  // no lift-off, no slip
  return balance_strategy(r.trajectory);
}

TEST(Strategies, TheExamplesUseTheirStrategies) {
  const nlohmann::json ankle = strategy_of("strategy-ankle"), hip = strategy_of("strategy-hip"),
                       mixed = strategy_of("strategy-mixed");
  ASSERT_FALSE(ankle.is_null());
  EXPECT_GT(ankle["ankle_share"].get<double>(), 0.7);
  EXPECT_GT(hip["hip_share"].get<double>(), 0.6);
  // the stiff body sways as one inverted pendulum: its centre of pressure follows the centre
  // of mass closely, and beyond it (cop = com - (h / g) com'')
  EXPECT_GT(ankle["cop_com_correlation"].get<double>(), 0.85);
  EXPECT_GT(ankle["cop_com_slope"].get<double>(), 1.0);
  // the hip strategy's bending decouples them
  EXPECT_LT(hip["cop_com_correlation"].get<double>(), ankle["cop_com_correlation"].get<double>());
  // the optimal mix holds the centre of mass closest
  EXPECT_LT(mixed["com_excursion_m"].get<double>(), 0.5 * ankle["com_excursion_m"].get<double>());
  for (const auto* s : {&ankle, &hip, &mixed}) {
    EXPECT_NEAR((*s)["ankle_share"].get<double>() + (*s)["hip_share"].get<double>(), 1.0, 1e-12);
  }
}

// the measure on a made-up record: the ankle's torque changes three times the hip's, the
// centre of pressure is 2 com + 0.01
TEST(Strategies, TheMeasureOfAKnownRecord) {
  Trajectory tr;
  for (const char* c :
       {"time", "ankle_torque", "hip_torque", "foot.cop", "foot.cop_margin", "com_along"})
    tr.add_column(c, "");
  for (int i = 0; i < 100; ++i) {
    const double t = 0.01 * i, com = 0.02 * std::sin(3 * t);
    double* row = tr.new_row();
    row[0] = t;
    row[1] = 5.0 + 3.0 * std::sin(3 * t);
    row[2] = -1.0 + 1.0 * std::sin(3 * t);
    row[3] = 2 * com + 0.01;
    row[4] = 0.05;
    row[5] = com;
  }
  const nlohmann::json s = balance_strategy(tr);
  EXPECT_NEAR(s["ankle_share"].get<double>(), 0.75, 1e-12);
  EXPECT_NEAR(s["cop_com_slope"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(s["cop_com_correlation"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(s["centre_of_pressure"], "foot.cop");
  // a model without an ankle and a hip actuator has no strategy
  Trajectory plain;
  plain.add_column("time", "s");
  plain.new_row()[0] = 0.0;
  EXPECT_TRUE(balance_strategy(plain).is_null());
}

}  // namespace
}  // namespace sepdyn
