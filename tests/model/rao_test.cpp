// Response amplitude operators (model/sea_spectrum.hpp, profile type rao) against closed forms:
// one regular wave of amplitude A through the table gives A G(w) cos(w t + phase + P(w)), G and P
// interpolated linearly and held beyond the table; a unit RAO gives the sea itself, bit for bit;
// two responses of one sea keep its phases; and a bad table is refused by name.

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/model/sea_spectrum.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const ResponseTable kHeave{{0.2, 0.6, 1.0}, {1.0, 0.8, 0.2}, {0.0, -0.4, -1.6}};

TEST(ResponseAmplitudeOperator, ARegularWavesResponseIsTheTablesGainAndPhase) {
  const double a = 1.5, phase = 0.3;
  // on a table point, between two (w = 0.8: G = 0.5, P = -1.0) and beyond the last (held)
  const double w_at[] = {0.6, 0.8, 1.4}, gain[] = {0.8, 0.5, 0.2}, lead[] = {-0.4, -1.0, -1.6};
  for (int k = 0; k < 3; ++k) {
    const MotionProfile p = wave_response(a, w_at[k], phase, kHeave);
    for (double t = 0.0; t < 20.0; t += 0.37) {
      const double x = w_at[k] * t + phase + lead[k];
      const ProfileSample s = p.sample(t);
      EXPECT_NEAR(s.value, a * gain[k] * std::cos(x), 1e-12) << w_at[k] << " " << t;
      EXPECT_NEAR(s.acceleration, -a * gain[k] * w_at[k] * w_at[k] * std::cos(x), 1e-12);
    }
  }
}

TEST(ResponseAmplitudeOperator, AUnitOperatorGivesTheSeaItselfAndOneSeaKeepsItsPhases) {
  SeaState sea;
  sea.significant_height = 3.3;
  sea.peak_period = 9.7;
  sea.gamma = 1.0;
  sea.seed = 5;
  const MotionProfile eta = sea_elevation(sea);
  const MotionProfile unit = sea_response(sea, {{0.1}, {1.0}, {0.0}});
  // a constant gain and phase lead of pi: the sea scaled and turned over
  const MotionProfile flipped = sea_response(sea, {{0.1}, {0.25}, {std::numbers::pi}});
  for (double t = 0.0; t < 100.0; t += 0.7) {
    EXPECT_EQ(unit.sample(t).value, eta.sample(t).value) << t;
    EXPECT_NEAR(flipped.sample(t).value, -0.25 * eta.sample(t).value, 1e-12) << t;
  }
}

std::string ship() {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/ship-sea-state-5.yaml";
}

// in a run, the deck's heave through the example's own heave table at w = 0.7 (between 0.6 and
// 0.8: G = 0.75, P = -0.55), for a wave of 1 m
TEST(ResponseAmplitudeOperator, TheDeckHeavesAsTheOperatorSays) {
  const ScenarioFile file = load_scenario(
      ship(), {"base.y.profile.sea=null", "base.y.profile.wave={amplitude: 1, frequency: 0.7}",
               "base.tilt.profile={type: constant, value: 0}", "simulation.end_time=20"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, 0);
    EXPECT_NEAR(tr.at(i, "yb"), 0.75 * std::cos(0.7 * t - 0.55), 1e-12) << t;
  }
}

TEST(ResponseAmplitudeOperator, BadTablesAreRefusedByName) {
  const std::string table = "base.y.profile.rao=";
  EXPECT_THAT(
      [&] {
        load_scenario(ship(), {table + "{frequency: [0.2, 0.6, 0.4], gain: [1, 1, 1], phase: "
                                       "[0, 0, 0]}"});
      },
      ThrowsMessage<InputError>(HasSubstr(
          "rao.frequency[2] = 0.4: must increase (an RAO table is monotonic in frequency)")));
  EXPECT_THAT(
      [&] { load_scenario(ship(), {table + "{frequency: [0.2, 0.6], gain: [1], phase: [0, 0]}"}); },
      ThrowsMessage<InputError>(HasSubstr("rao.gain = 1 values: one per frequency (2)")));
  EXPECT_THAT(
      [&] { load_scenario(ship(), {"base.y.profile.wave={amplitude: 1, frequency: 0.7}"}); },
      ThrowsMessage<InputError>(HasSubstr("wave = given with sea: give the sea")));
}

// a deck moved by a recorded table (examples/deck/recorded-motion.yaml): one CSV of time, heave
// and roll, each coordinate its column by the header's name; at the table's times the deck is
// where the table says (the file was written from two sines, to 12 decimals)
TEST(RecordedDeckMotion, EachCoordinateReadsItsColumnOfOneFile) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/recorded-motion.yaml";
  const ScenarioFile scenario = load_scenario(file);
  const SimulationResult r = run(scenario.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, 0);
    EXPECT_NEAR(tr.at(i, "yb"), 0.3 * std::sin(0.6 * t) + 0.1 * std::sin(1.3 * t + 1), 1e-11) << t;
    EXPECT_NEAR(tr.at(i, "phib"), 0.04 * std::sin(0.5 * t + 0.3), 1e-11) << t;
  }
  EXPECT_THAT([&] { load_scenario(file, {"base.y.profile.column=pitch"}); },
              ThrowsMessage<InputError>(
                  HasSubstr("no value column 'pitch' (the header names time, heave, roll)")));
}

}  // namespace
}  // namespace sepdyn
