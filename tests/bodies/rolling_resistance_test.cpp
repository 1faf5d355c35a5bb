// A wheel's rolling resistance against closed forms (examples/bodies/wheel.yaml's disc: 2 kg,
// R = 0.3 m, I = m R^2 / 2). The surface's moment on the wheel is Coulomb's law on its rotation:
// at most c R N while it is held, c R N against the rotation while it turns.
// - rolling on the level at v0, it slows at c N / (m + I / R^2) = 2/3 c g, stops at
//   t = v0 / (2/3 c g), and stays; the resistance has turned all its kinetic energy into heat;
// - at rest on a slope a, it needs the moment m g sin(a) R: held while tan(a) <= c, rolling down
//   at g (sin a - c cos a) / (1 + I / (m R^2)) beyond.

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kR = 0.3, kMass = 2.0, kInertia = kMass * kR * kR / 2, kG = 9.81;

ScenarioFile wheel(std::vector<std::string> sets) {
  sets.push_back("simulation.energy_accounting=true");
  return load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/wheel.yaml", sets);
}

TEST(RollingResistance, ARollingWheelSlowsAtTwoThirdsCgAndStops) {
  const double c = 0.1, v0 = 2.0;
  const ScenarioFile file =
      wheel({"base.tilt.profile.value=0", "contacts[0].wheel.rolling_resistance=0.1",
             "initial.qd={xw: 2, thw: -2 / 0.3}", "simulation.end_time=5"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const double decel = c * kMass * kG / (kMass + kInertia / (kR * kR));
  const double stop = v0 / decel;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, EventKind::RollStop);
  // the stop fires when the rate has turned a hair (1e-7 m/s over R) past zero, as a stick does:
  // 1.5e-7 s late at this deceleration
  EXPECT_NEAR(r.events[0].time, stop, 2e-7);
  EXPECT_EQ(r.events[0].roll_from, -1);  // turning clockwise (x + R theta = 0)
  EXPECT_EQ(r.events[0].roll_to, 0);
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, 0), rolling = std::min(t, stop);
    EXPECT_NEAR(tr.at(i, "xw"), v0 * rolling - 0.5 * decel * rolling * rolling, 1e-8) << t;
    EXPECT_NEAR(tr.at(i, "xw") + kR * tr.at(i, "thw"), 0.0, 1e-9) << t;
    EXPECT_NEAR(tr.at(i, "rim.normal"), kMass * kG, 1e-8) << t;
    if (t < stop - 1e-6) {
      // the moment against the clockwise turning, c R N, and the shear that decelerates the disc
      EXPECT_NEAR(tr.at(i, "rim.rolling_moment"), c * kR * kMass * kG, 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "rim.shear"), -kMass * decel, 1e-8) << t;
      EXPECT_EQ(tr.at(i, "rim.roll"), -1.0) << t;
    } else if (t > stop + 1e-6) {
      // held, with nothing to hold but the hair of rate it stopped with (3e-7 rad/s), damped
      EXPECT_NEAR(tr.at(i, "rim.rolling_moment"), 0.0, 1e-5) << t;
      EXPECT_NEAR(tr.at(i, "xw"), v0 * stop / 2, 1e-8) << t;
      EXPECT_EQ(tr.at(i, "rim.roll"), 0.0) << t;
    }
  }
  // the kinetic energy, 1/2 (m + I / R^2) v0^2, is the resistance's heat
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "friction_dissipation"), 0.5 * (kMass + kInertia / (kR * kR)) * v0 * v0,
              1e-7);
  EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-7);
  const nlohmann::json summary = make_summary(file, r);
  EXPECT_EQ(summary["events"][0]["kind"], "roll stop");
  EXPECT_EQ(summary["events"][0]["roll_to"], 0);
}

TEST(RollingResistance, OnASlopeTheWheelIsHeldWhileTanAIsBelowC) {
  const double c = 0.25;
  for (const double slope : {0.2, 0.3}) {
    SCOPED_TRACE(slope);
    const double a = std::atan(slope);
    const ScenarioFile file = wheel({"base.tilt.profile.value=atan(" + std::to_string(slope) + ")",
                                     "contacts[0].wheel.rolling_resistance=" + std::to_string(c)});
    const SimulationResult r = run(file.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const Trajectory& tr = r.trajectory;
    const std::size_t last = tr.num_rows() - 1;
    const double t = tr.at(last, 0);
    EXPECT_NEAR(tr.at(last, "rim.normal"), kMass * kG * std::cos(a), 1e-8);
    if (slope < c) {
      // held: no event, no motion, the moment that holds it m g sin(a) R (clockwise)
      EXPECT_TRUE(r.events.empty());
      EXPECT_NEAR(tr.at(last, "xw"), 0.0, 1e-9);
      EXPECT_NEAR(tr.at(last, "rim.rolling_moment"), -kMass * kG * std::sin(a) * kR, 1e-8);
      EXPECT_NEAR(tr.at(last, "rim.shear"), kMass * kG * std::sin(a), 1e-8);
    } else {
      // it cannot be held: it rolls down from the start, against c R N
      ASSERT_EQ(r.events.size(), 1u);
      EXPECT_TRUE(r.events[0].at_start);
      EXPECT_EQ(r.events[0].kind, EventKind::RollOnset);
      EXPECT_EQ(r.events[0].roll_to, 1);  // down the slope (-x) turning counter-clockwise
      const double accel =
          -kG * (std::sin(a) - c * std::cos(a)) / (1 + kInertia / (kMass * kR * kR));
      EXPECT_NEAR(tr.at(last, "xw"), 0.5 * accel * t * t, 1e-9);
      EXPECT_NEAR(tr.at(last, "rim.rolling_moment"), -c * kR * kMass * kG * std::cos(a), 1e-8);
      EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-8);
    }
  }
}

TEST(RollingResistance, BadValuesNameTheField) {
  EXPECT_THAT([] { wheel({"contacts[0].wheel.rolling_resistance=-0.1"}); },
              ThrowsMessage<InputError>(HasSubstr("rolling_resistance = -0.1: must be >= 0")));
  EXPECT_THAT(
      [] {
        wheel({"contacts[0].wheel.rolling_resistance=0.1",
               "contacts[0].compliance={stiffness: 1e6}"});
      },
      ThrowsMessage<InputError>(HasSubstr("rolling_resistance = given: a compliant contact")));
}

}  // namespace
}  // namespace sepdyn
