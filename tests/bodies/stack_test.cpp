// Three boxes stacked on a slowly tilting base (examples/bodies/stack.yaml): each box, or the
// boxes above an interface together, slides when tan(phi) reaches that interface's mu, and tips
// over its downhill edge when tan(phi) reaches its half-width over its centre of mass's height.
// Whichever comes first happens first, at the angle the statics give; the quasi-static tilt
// (0.05 rad/s) leaves its inertial loads below 1e-4 rad of the angle. A box's two corners share
// its shear by their normal forces (docs/contact.md), so they reach their cones together.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kRate = 0.05;  // rad/s, the base's tilt rate

SimulationResult run_stack(std::vector<std::string> sets) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/stack.yaml", sets);
  return run(file.scenario);
}

// the top box made wide (0.3 x 0.1), so that it tips only at atan(0.15 / 0.05) = 1.25 rad
const std::vector<std::string> kWideTop = {"subsystems[2].bodies[0].inertia=(0.3^2+0.1^2)/12",
                                           "subsystems[2].points[0].at=[-0.15,-0.05]",
                                           "subsystems[2].points[1].at=[0.15,-0.05]",
                                           "contacts[4].at=[-0.15,0.1]",
                                           "contacts[5].at=[0.15,0.1]",
                                           "initial.q.y3=0.45"};

// the first events, all at the same instant, as (contact, kind) and that instant's tilt
struct First {
  double tilt = NAN;
  std::vector<std::string> contacts;
  std::vector<EventKind> kinds;
};
First first_events(const SimulationResult& r) {
  First f;
  if (r.events.empty()) return f;
  f.tilt = kRate * r.events.front().time;
  for (const ContactEvent& e : r.events) {
    if (e.time > r.events.front().time + 1e-9) break;
    f.contacts.push_back(e.contact);
    f.kinds.push_back(e.kind);
  }
  return f;
}

TEST(Stack, TheTallTopBoxTipsFirstAtItsAspectAngle) {
  const SimulationResult r = run_stack({});
  ASSERT_TRUE(r.completed) << r.error;
  const First f = first_events(r);
  // box 3 (0.1 wide, 0.3 tall) tips at atan(0.05 / 0.15), before any interface slides
  // (atan(0.7) = 0.61 rad is the lowest slide)
  EXPECT_NEAR(f.tilt, std::atan(0.05 / 0.15), 1e-4);
  ASSERT_EQ(f.contacts, std::vector<std::string>{"b3r"});  // its uphill corner lifts
  EXPECT_EQ(f.kinds[0], EventKind::LiftOff);
  // then it rolls over its downhill corner, slides, and falls off box 2's end: at the end neither
  // of its corners is on box 2, and they left after the tipping
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_EQ(static_cast<ContactMode>(static_cast<int>(tr.at(last, "b3l.mode"))),
            ContactMode::Separated);
  EXPECT_EQ(static_cast<ContactMode>(static_cast<int>(tr.at(last, "b3r.mode"))),
            ContactMode::Separated);
  bool left = false;
  for (const ContactEvent& e : r.events) {
    if (e.contact == "b3l" && (e.kind == EventKind::OffEdge || e.kind == EventKind::LiftOff))
      left = e.time > r.events.front().time;
  }
  EXPECT_TRUE(left);
}

TEST(Stack, WithAWideTopBoxTheLowestFrictionInterfaceSlidesFirst) {
  std::vector<std::string> sets = kWideTop;
  sets.push_back("simulation.end_time=12.5");
  const SimulationResult r = run_stack(sets);
  ASSERT_TRUE(r.completed) << r.error;
  const First f = first_events(r);
  // box 2, carrying box 3, slides on box 1 at atan(0.7); box 2's two corners slip together
  EXPECT_NEAR(f.tilt, std::atan(0.7), 1e-4);
  EXPECT_EQ(f.contacts, (std::vector<std::string>{"b2l", "b2r"}));
  for (const EventKind k : f.kinds) EXPECT_EQ(k, EventKind::SlipOnset);
  // until then every corner held its share: each corner's friction demand is tan(phi), the same
  // at both corners of a box, however unequal their normal forces
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 100; i < tr.num_rows(); i += 97) {
    const double t = tr.at(i, 0);
    if (kRate * t > f.tilt - 1e-3) break;
    for (const char* c : {"b1l", "b1r", "b2l", "b2r", "b3l", "b3r"}) {
      const std::string name(c);
      EXPECT_NEAR(tr.at(i, name + ".shear") / tr.at(i, name + ".normal"), std::tan(kRate * t), 2e-4)
          << name << " at " << t;
    }
  }
}

TEST(Stack, WithASlipperyBaseTheWholeStackSlidesFirst) {
  std::vector<std::string> sets = kWideTop;
  for (const char* s : {"contacts[0].friction_static=0.5", "contacts[1].friction_static=0.5",
                        "simulation.end_time=9.5"})
    sets.emplace_back(s);
  const SimulationResult r = run_stack(sets);
  ASSERT_TRUE(r.completed) << r.error;
  const First f = first_events(r);
  EXPECT_NEAR(f.tilt, std::atan(0.5), 1e-4);
  EXPECT_EQ(f.contacts, (std::vector<std::string>{"b1l", "b1r"}));
  for (const EventKind k : f.kinds) EXPECT_EQ(k, EventKind::SlipOnset);
}

}  // namespace
}  // namespace sepdyn
