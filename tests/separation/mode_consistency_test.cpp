// Choosing contact modes at events: Painleve's paradox (a rod sliding on a rough floor, where
// neither sliding, sticking nor leaving satisfies complementarity) is an error that says so, a
// moving contact only slides the way it moves, and the chattering bound stops a run.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

// a uniform rod, half-length l = 1, mass 1 (I = m l^2 / 3), its lower end on the floor at angle
// th = 60 degrees, the end sliding towards -x at 1 m/s
ScenarioFile rod(double mu) {
  const std::string text = R"(
name: painleve-rod
model:
  name: rod
  gravity: 10
  bodies:
    - {name: rod, mass: 1, inertia: 1/3}
  joints:
    - {type: floating, child: rod, coordinates: [x, y, th]}
  points:
    - {name: end, body: rod, at: [-1, 0]}
contacts:
  - {name: end, point: end, at: [0, 0], friction_static: MU, friction_kinetic: MU}
initial:
  q: {x: cos(pi/3), y: sin(pi/3), th: pi/3}
simulation: {end_time: 1}
)";
  std::string t = text;
  t.replace(t.find("MU"), 2, std::to_string(mu));
  t.replace(t.find("MU"), 2, std::to_string(mu));
  return parse_scenario(t, "rod.yaml", {});
}

// the end's normal acceleration while sliding towards -x:
//   y_end'' = -g + lambda_n / m (1 + 3 cos^2 th - 3 mu sin th cos th)
// so with zero gap acceleration lambda_n = m g / (1 + 3 cos^2 th - 3 mu sin th cos th)
double sliding_normal_force(double mu) {
  const double th = std::numbers::pi / 3;
  return 10.0 / (1 + 3 * std::cos(th) * std::cos(th) - 3 * mu * std::sin(th) * std::cos(th));
}

struct SlidingRod {
  ScenarioFile file;
  Workspace ws;
  Eigen::VectorXd x;
  explicit SlidingRod(double mu)
      : file(rod(mu)),
        ws(file.scenario.system->make_workspace()),
        x(file.scenario.initial_state()) {
    x[3] = -1.0;  // xd: the file starts at rest (stuck); the end slides towards -x
  }
  ModeSet sliding(int slip) const {
    ModeSet m = file.scenario.system->initial_modes();
    m.mode[0] = ContactMode::Sliding;
    m.slip[0] = slip;
    return m;
  }
};

TEST(ModeConsistency, SlidingNormalForceMatchesTheRodByHand) {
  for (double mu : {0.5, 1.0, 2.0}) {
    SlidingRod r(mu);
    modes_consistent(*r.file.scenario.system, r.ws, 0.0, r.x, r.sliding(-1));
    ASSERT_NEAR(r.ws.constrained.contacts[0].gap_rate[0], -1.0, 1e-12);
    EXPECT_NEAR(r.ws.constrained.contact_force[0][1], sliding_normal_force(mu), 1e-9) << mu;
    EXPECT_NEAR(r.ws.constrained.contact_force[0][0], mu * sliding_normal_force(mu), 1e-9) << mu;
  }
}

TEST(ModeConsistency, AMovingContactSlidesOnlyTheWayItMoves) {
  SlidingRod r(0.5);
  const System& s = *r.file.scenario.system;
  EXPECT_TRUE(modes_consistent(s, r.ws, 0.0, r.x, r.sliding(-1)));
  EXPECT_FALSE(modes_consistent(s, r.ws, 0.0, r.x, r.sliding(+1)));  // friction would push it on
}

TEST(ModeConsistency, PainlevesParadoxIsReportedAsNoConsistentMode) {
  // mu = 2 > 4/3: sliding needs a pull (lambda_n < 0), and leaving, the end falls into the floor
  ASSERT_LT(sliding_normal_force(2.0), 0.0);
  SlidingRod r(2.0);
  const System& s = *r.file.scenario.system;
  const ModeSet sliding = r.sliding(-1);
  EXPECT_FALSE(modes_consistent(s, r.ws, 0.0, r.x, sliding));
  ModeSet separated = sliding;
  separated.mode[0] = ContactMode::Separated;
  EXPECT_FALSE(modes_consistent(s, r.ws, 0.0, r.x, separated));
  // the lift-off event of the sliding end: nothing is consistent
  r.ws.modes = sliding;
  std::vector<int> found(static_cast<std::size_t>(s.num_events()), 0);
  found[0] = -1;
  try {
    switch_modes(s, r.ws, 0.0, r.x, found);
    FAIL() << "no error";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no contact mode is consistent"), std::string::npos) << what;
    EXPECT_NE(what.find("Painleve"), std::string::npos) << what;
    EXPECT_NE(what.find("end sliding"), std::string::npos) << what;
  }
  // below the paradox's friction the same event resolves
  SlidingRod ok(1.0);
  ASSERT_GT(sliding_normal_force(1.0), 0.0);
  ok.ws.modes = ok.sliding(-1);
  EXPECT_NO_THROW(switch_modes(*ok.file.scenario.system, ok.ws, 0.0, ok.x, found));
  EXPECT_EQ(ok.ws.modes.mode[0], ContactMode::Sliding);  // it keeps sliding, pressing
}

// an inverted V of two unit legs (no gravity) standing on a platform, feet 1 m apart, whose
// downward acceleration grows from zero (y_b = -t^3/6): at t = 0 both normal forces are exactly
// zero, and after it either foot would have to pull to stay. The event finds one lift-off; the
// other foot leaves with it.
TEST(ModeConsistency, AContactUnloadedWithTheOneThatLiftsOffLeavesToo) {
  const ScenarioFile f = parse_scenario(R"(
name: unloading-legs
model:
  name: legs
  gravity: 0
  bodies:
    - {name: leg2, mass: 1, inertia: 1/12, com: [0, -0.5]}
    - {name: leg3, mass: 1, inertia: 1/12, com: [0, -0.5]}
  joints:
    - {type: floating, child: leg2, coordinates: [x, y, th2]}
    - {type: revolute, parent: leg2, child: leg3, parent_point: [0, 0], child_point: [0, 0],
       coordinate: th3}
  points:
    - {name: foot2, body: leg2, at: [0, -1]}
    - {name: foot3, body: leg3, at: [0, -1]}
base:
  y: {mode: prescribed, profile: {type: polynomial, coefficients: [0, 0, 0, -1/6]}}
contacts:
  - {name: foot2, point: foot2, at: [-0.5, 0], friction_static: 1, friction_kinetic: 1}
  - {name: foot3, point: foot3, at: [0.5, 0], friction_static: 1, friction_kinetic: 1}
initial:
  q: {x: 0, y: sqrt(3)/2, th2: -pi/6, th3: pi/6}
simulation: {end_time: 1}
)",
                                        "legs.yaml", {});
  const System& s = *f.scenario.system;
  Workspace ws = s.make_workspace();
  Eigen::VectorXd x = f.scenario.initial_state();  // the body's coordinates are the base's
  // riding on one foot after t = 0 takes a pull: the legs would fold towards the falling
  // platform, and the foot must drag them down with it
  ModeSet one = s.initial_modes();
  one.mode[0] = ContactMode::Separated;
  modes_consistent(s, ws, 0.1, x, one);
  EXPECT_LT(ws.constrained.contact_force[1][1], -1e-3);
  // while both feet hold, the pull is shared: their forces vanish together at t = 0
  modes_consistent(s, ws, 0.0, x, s.initial_modes());
  ASSERT_LT(std::abs(ws.constrained.contact_force[0][1]), 1e-12);
  ASSERT_LT(std::abs(ws.constrained.contact_force[1][1]), 1e-12);
  // the lift-off event of foot2 at t = 0 releases both
  ws.modes = s.initial_modes();
  std::vector<int> found(static_cast<std::size_t>(s.num_events()), 0);
  found[0] = -1;
  const auto records = switch_modes(s, ws, 0.0, x, found);
  EXPECT_EQ(ws.modes.mode[0], ContactMode::Separated);
  EXPECT_EQ(ws.modes.mode[1], ContactMode::Separated);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].kind, EventKind::LiftOff);
}

TEST(Chattering, TooManySwitchesAtOneInstantStopTheRunAndSaySo) {
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/drop.yaml");
  SimulationOptions o = f.scenario.simulation;
  o.max_switches_at_one_instant = 0;  // the landing's one switch is already too many
  const SimulationResult r = simulate(*f.scenario.system, f.scenario.initial_state(), o);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("chatter"), std::string::npos) << r.error;
  EXPECT_GT(r.trajectory.num_rows(), 1u);  // the samples before it are kept
  o.max_switches_at_one_instant = 1;
  EXPECT_TRUE(simulate(*f.scenario.system, f.scenario.initial_state(), o).completed);
}

}  // namespace
}  // namespace sepdyn
