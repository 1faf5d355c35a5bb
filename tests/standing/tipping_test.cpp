// Graham's tipping criterion (motion-induced interruptions) against the simulated lift-off and
// against closed forms: on a quasi-static tilt ramp (examples/deck/tipping.yaml) the criterion
// falls through zero where the toe lifts, at tan(tilt) = (com_along - heel) / height; in a braking
// bus where the heel lifts, at a / g = (toe - com_along) / height; on a deck accelerating sideways
// at a, the ratio is a / g; a heave alone tips nothing.

#include <cmath>
#include <string>
#include <vector>

#include "support/trajectory_at.hpp"
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {
namespace {

using test::at_time;

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/" + name;
}

TEST(Tipping, OnATiltRampTheCriterionFallsThroughZeroWhereTheToeLifts) {
  const ScenarioFile file = load_scenario(example("tipping.yaml"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& lift = r.events.front();
  EXPECT_EQ(lift.contact, "toe");
  EXPECT_EQ(lift.kind, EventKind::LiftOff);
  const double rate = 0.01, tilt_lift = rate * lift.time;
  const nlohmann::json mii = make_summary(file, r)["motion_induced_interruptions"];
  ASSERT_EQ(mii["count"], 1);
  const double tilt_criterion = rate * mii["times_s"][0].get<double>();
  // the issue asks for 1 %; quasi-static, the two agree to a few 1e-6
  EXPECT_NEAR(tilt_criterion, tilt_lift, 1e-4 * tilt_lift);
  // Graham's form by hand at the lift-off: the centre of mass's height over the deck and its
  // place along it, from the plane's coordinates turned by the tilt; the heel at -0.06
  const Trajectory& tr = r.trajectory;
  const double x = at_time(tr, "com_x", lift.time), y = at_time(tr, "com_y", lift.time);
  const double height = -std::sin(tilt_lift) * x + std::cos(tilt_lift) * y;
  const double along = std::cos(tilt_lift) * x + std::sin(tilt_lift) * y;
  EXPECT_NEAR(at_time(tr, "com_along", lift.time), along, 1e-9);
  EXPECT_NEAR(std::tan(tilt_lift), (along + 0.06) / height, 1e-3 * std::tan(tilt_lift));
  // the ratio is tan(tilt) on the slow ramp (its centripetal part is 1e-4 of g)
  for (const double t : {1.0, 3.0, 6.0})
    EXPECT_NEAR(at_time(tr, "tipping_ratio", t), std::tan(rate * t), 1e-5) << t;
}

TEST(Tipping, ADeckAcceleratingSidewaysLoadsTheRatioAOverG) {
  const double a = 0.5, g = 9.81;
  const ScenarioFile file = load_scenario(
      example("tipping.yaml"),
      {"base={x: {mode: prescribed, profile: {type: polynomial, coefficients: [0, 0, 0.25]}}}",
       "simulation.end_time=2"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    // the deck pushes the person forward: the specific force points back, f = (-a, -g)
    EXPECT_NEAR(tr.at(i, "tipping_ratio"), a / g, 1e-12) << tr.at(i, 0);
  }
  // a / g = 0.051 is below the heel's (com_along + 0.06) / height = 0.067: no interruption
  // foretold, and none happens
  const nlohmann::json mii = make_summary(file, r)["motion_induced_interruptions"];
  EXPECT_EQ(mii["count"], 0);
  EXPECT_TRUE(r.events.empty());
}

// a braking bus (examples/deck/bus-braking.yaml): the floor's speed falls as a quintic from 15
// m/s over 11 s, so its deceleration is 15 * 30 u^2 (1 - u)^2 / 11 at u = t / 11; the heel lifts
// where a / g reaches (0.20 - com_along) / h, and the criterion says so first
TEST(Tipping, InABrakingBusTheHeelLiftsWhereTheCriterionSays) {
  const ScenarioFile file = load_scenario(example("bus-braking.yaml"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& lift = r.events.front();
  EXPECT_EQ(lift.contact, "heel");
  EXPECT_EQ(lift.kind, EventKind::LiftOff);
  const auto deceleration = [](double t) {
    const double u = t / 11.0;
    return 15.0 * 30.0 * u * u * (1 - u) * (1 - u) / 11.0;
  };
  const nlohmann::json mii = make_summary(file, r)["motion_induced_interruptions"];
  ASSERT_EQ(mii["count"], 1);
  const double foretold = deceleration(mii["times_s"][0].get<double>());
  const double lifted = deceleration(lift.time);
  EXPECT_NEAR(foretold, lifted, 0.01 * lifted);  // seen: 0.06 %
  // by hand from the recorded centre of mass: a / g = (0.20 - com_along) / h, the floor level
  const Trajectory& tr = r.trajectory;
  const double along = at_time(tr, "com_along", lift.time),
               height = at_time(tr, "com_y", lift.time);
  EXPECT_NEAR(lifted / 9.81, (0.20 - along) / height, 0.01 * lifted / 9.81);
}

TEST(Tipping, AHeaveAloneTipsNothing) {
  const ScenarioFile file = load_scenario(example("sea-heave.yaml"), {"simulation.end_time=20"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i)
    EXPECT_NEAR(r.trajectory.at(i, "tipping_ratio"), 0.0, 1e-12);
  const nlohmann::json mii = make_summary(file, r)["motion_induced_interruptions"];
  EXPECT_EQ(mii["count"], 0);
  EXPECT_TRUE(r.events.empty());
}

}  // namespace
}  // namespace sepdyn
