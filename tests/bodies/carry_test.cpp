// The paper biped carrying a box against its torso while the platform spins up slowly
// (examples/bodies/carry.yaml): a contact pair between two subsystems, on a body of the built-in.
// The box is held by the hands (its far bottom corner) and the chest (its top inner corner). In
// the torso's frame, the gravito-inertial load per unit mass a' on the box's centre, at
// r' = (-0.1, 0.2) from the hands, presses the top on the chest while its moment about the hands,
// r'_x a'_y - r'_y a'_x, is negative (clockwise pushes the top away); the chest lets go where the
// moment is zero, with a' = R(th1)^T (betad^2 (r + x_box), -g) for the torso tilted by th1.

#include <cmath>
#include <string>

#include "support/trajectory_at.hpp"
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using test::at_time;

constexpr double kG = 10.0, kR = 3.0, kMass = 4.0;

// the moment about the hands of the box's gravito-inertial load, over m g times the 0.1 m lever
double release_moment(const Trajectory& tr, double t) {
  const double th1 = at_time(tr, "biped/th1", t), betad = at_time(tr, "betad", t);
  const double ax = betad * betad * (kR + at_time(tr, "xbox", t)), ay = -kG;
  // the torso's axes in the plane: y' = (sin th1, cos th1) (th1 from +y towards +x), x' normal
  const double axp = ax * std::cos(th1) - ay * std::sin(th1);
  const double ayp = ax * std::sin(th1) + ay * std::cos(th1);
  return (-0.1 * ayp - 0.2 * axp) / (0.1 * kG);
}

TEST(Carry, TheChestLetsTheBoxGoWhereTheLoadsMomentAboutTheHandsVanishes) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/carry.yaml");
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  ASSERT_FALSE(r.events.empty());
  // the first event: the chest's lift-off, with the support force gone
  const ContactEvent& release = r.events.front();
  EXPECT_EQ(release.contact, "chest");
  EXPECT_EQ(release.kind, EventKind::LiftOff);
  EXPECT_NEAR(release.force[1], 0.0, 1e-6 * kMass * kG);
  // the quasi-static statics of the box at that instant: zero moment about the hands (the spin-up
  // takes 15 s, so the box's own inertia leaves a few 1e-5 of m g times the lever)
  EXPECT_NEAR(release_moment(tr, release.time), 0.0, 2e-4);
  // and before it the moment was pressing the top on the chest, the chest pushing back as the
  // statics say: N = m g (moment) / (0.4 m lever) in the torso's frame (seen: within 2e-3 N)
  for (const double t : {2.0, 5.0, 8.0, 9.0}) {
    ASSERT_LT(t, release.time);
    const double m = release_moment(tr, t);
    EXPECT_GT(m, 0.0) << t;
    EXPECT_NEAR(at_time(tr, "chest.normal", t), kMass * kG * 0.1 * m / 0.4, 1e-4 * kMass * kG) << t;
  }
  // the upright torso at rest: the spin has not started, the box leans with m g / 4 on the chest
  EXPECT_NEAR(release_moment(tr, 0.0), 1.0, 1e-12);
  // without its chest the box tips out about the hands, which hold until they slip and it falls
  ASSERT_GE(r.events.size(), 3u);
  EXPECT_EQ(r.events[1].contact, "hands");
  EXPECT_EQ(r.events[1].kind, EventKind::SlipOnset);
  EXPECT_EQ(r.events[2].contact, "hands");
  EXPECT_GT(at_time(tr, "abox", r.events[1].time) + at_time(tr, "biped/th1", r.events[1].time),
            -1.0)
      << "tipped away from the torso (clockwise) before it slipped";
  EXPECT_LT(at_time(tr, "abox", r.events[1].time) + at_time(tr, "biped/th1", r.events[1].time),
            0.0);
}

}  // namespace
}  // namespace sepdyn
