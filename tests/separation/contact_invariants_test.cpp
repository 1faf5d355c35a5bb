// What every contact must satisfy at every sample of every example scenario, whatever its story:
// a stuck contact pushes and stays inside its friction cone, a sliding one pushes and its
// friction never does positive work, an active one does not penetrate, and every event is named
// by what happened. Plus the regression cases that broke these before (the spin-up's slip that
// turned back, starts whose own modes could not hold).

#include <cmath>
#include <filesystem>
#include <set>

#include "support/example_files.hpp"
#include "support/recorded_gaps.hpp"
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

// the invariants of one run, each failure naming the contact and the time
void expect_physical_contacts(const ScenarioFile& file, const SimulationResult& r) {
  const System& system = *file.scenario.system;
  const ContactTolerances& tol = system.tolerances();
  const Trajectory& tr = r.trajectory;
  for (const Contact& c : system.contacts()) {
    const std::string& n = c.spec.name;
    const auto mode = tr.column(n + ".mode"), shear = tr.column(n + ".shear"),
               normal = tr.column(n + ".normal"), gap = tr.column(n + ".gap"),
               slip = tr.column(n + ".slip_velocity");
    for (std::size_t i = 0; i < tr.num_rows(); ++i) {
      const double t = tr.at(i, 0), fn = tr.at(i, normal), ft = tr.at(i, shear);
      const auto m = static_cast<ContactMode>(static_cast<int>(tr.at(i, mode)));
      if (!c.spec.unilateral || m == ContactMode::Separated) continue;
      ASSERT_GE(fn, -tol.force) << file.source << ": " << n << " pulls at t = " << t;
      ASSERT_GT(tr.at(i, gap), -1e-6) << file.source << ": " << n << " penetrates at t = " << t;
      if (m == ContactMode::Stuck) {
        ASSERT_LE(std::abs(ft), c.spec.friction_static * fn + tol.force)
            << file.source << ": " << n << " stuck outside its cone at t = " << t;
      } else {
        // friction power, shear times slip velocity: dissipated, never supplied
        ASSERT_LE(ft * tr.at(i, slip), 1e-9 * std::max(1.0, std::abs(fn)))
            << file.source << ": " << n << "'s friction does work at t = " << t;
      }
    }
  }
  // no point passes through its surface (a link through the platform, a leg through the other):
  // between two samples over the surface its gap does not go from outside to inside
  const auto gaps = test::recorded_gaps(system, tr);
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    for (std::size_t row = 1; row < gaps.size(); ++row) {
      const test::RecordedGap &before = gaps[row - 1][c], &after = gaps[row][c];
      if (!before.over_surface || !after.over_surface) continue;
      ASSERT_FALSE(before.normal > 1e-6 && after.normal < -1e-6)
          << file.source << ": " << system.contacts()[c].spec.name
          << " passes through at t = " << tr.at(row, 0);
    }
  }
  std::set<std::pair<double, std::string>> seen;
  for (const ContactEvent& e : r.events) {
    EXPECT_NE(e.kind, EventKind::None) << file.source << ": " << e.contact << " at " << e.time;
    EXPECT_TRUE(seen.insert({e.time, e.contact}).second)
        << file.source << ": two records of " << e.contact << " at t = " << e.time;
    // named by what happened: the mode change, or the impulse
    const EventKind happened = transition_kind(e.from, e.slip_from, e.to, e.slip_to);
    const bool impacted = e.impulse != Vector2::Zero();
    const bool fits = e.kind == happened ||
                      (e.kind == EventKind::OffEdge && happened == EventKind::LiftOff) ||
                      (impacted && e.kind == EventKind::Touchdown &&
                       e.from == ContactMode::Separated && e.to != ContactMode::Separated) ||
                      (impacted && e.kind == EventKind::Impact &&
                       (happened == EventKind::None || e.to == ContactMode::Separated)) ||
                      // a wheel that starts or stops turning against its surface, in one mode
                      (happened == EventKind::None && e.roll_from != e.roll_to &&
                       e.kind == (e.roll_to == 0 ? EventKind::RollStop : EventKind::RollOnset));
    EXPECT_TRUE(fits) << file.source << ": " << e.contact << " at " << e.time << " is called "
                      << to_string(e.kind) << " but went " << to_string(e.from) << " -> "
                      << to_string(e.to);
  }
}

TEST(ContactInvariants, HoldAtEverySampleOfEveryExample) {
  const auto files = test::example_scenarios();
  ASSERT_GE(files.size(), 10u);
  for (const std::string& path : files) {
    const ScenarioFile file = load_scenario(path);
    const SimulationResult r = run(file.scenario);
    EXPECT_TRUE(r.completed) << path << ": " << r.error;
    expect_physical_contacts(file, r);
  }
}

// the inner foot of the spin-up reaches its cone with 3.5 N left on it and starts to slide; its
// slip turns back at once, and sliding the other way would need a pull: it lifts off. (It used
// to keep sliding the old way, with its friction pushing it on: +38 J over a second.)
TEST(ContactInvariants, TheSpinUpsSlipThatTurnsBackIsALiftOff) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/spin-up.yaml");
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  expect_physical_contacts(file, r);
  std::vector<ContactEvent> foot3;
  for (const auto& e : r.events) {
    if (e.contact == "foot3") foot3.push_back(e);
  }
  ASSERT_GE(foot3.size(), 2u);
  EXPECT_EQ(foot3[0].kind, EventKind::SlipOnset);
  EXPECT_NEAR(foot3[0].time, 15.907, 1e-3);
  EXPECT_EQ(foot3[1].kind, EventKind::LiftOff);
  EXPECT_EQ(foot3[1].from, ContactMode::Sliding);
  EXPECT_LT(foot3[1].time - foot3[0].time, 1e-3);
}

// the spin-up's fall, to its end: the outer foot slides off the platform's edge and the outer
// leg swings through the inner one (with nothing between them, th2 - th3 reaches +1.03 rad);
// with the body's contacts the legs meet in a plastic impact that loses energy, move together
// (th2 = th3), and the run ends completed, when the centre of mass is below the platform
TEST(ContactInvariants, TheSpinUpsLegsMeetInsteadOfPassingThrough) {
  const std::string path = std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/spin-up.yaml";
  const auto crossing = [](const SimulationResult& r) {
    double most = -INFINITY;
    for (std::size_t i = 0; i < r.trajectory.num_rows(); ++i)
      most = std::max(most, r.trajectory.at(i, "th2") - r.trajectory.at(i, "th3"));
    return most;
  };
  const ScenarioFile bare = load_scenario(path, {"model.body_contacts=false"});
  const SimulationResult through = run(bare.scenario);
  ASSERT_TRUE(through.completed) << through.error;
  EXPECT_GT(crossing(through), 0.5);  // the defect the body contacts remove

  const ScenarioFile file = load_scenario(path);
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  expect_physical_contacts(file, r);
  EXPECT_LT(crossing(r), 1e-9);
  const ContactEvent* legs = nullptr;
  for (const auto& e : r.events) {
    if (e.contact.rfind("legs_", 0) == 0 && !legs) legs = &e;
  }
  ASSERT_NE(legs, nullptr);
  EXPECT_EQ(legs->kind, EventKind::Impact);
  EXPECT_GT(legs->energy_lost, 1.0);
  EXPECT_NE(r.stopped_by.find("com_y"), std::string::npos) << r.stopped_by;
  const std::size_t last = r.trajectory.num_rows() - 1;
  EXPECT_LT(r.trajectory.at(last, "com_y"), -0.5);
  EXPECT_LT(r.trajectory.at(last, 0), 30.0);
  // off the edge: the outer foot left the platform sliding, beyond x = 1
  bool off_edge = false;
  for (const auto& e : r.events) off_edge = off_edge || e.kind == EventKind::OffEdge;
  EXPECT_TRUE(off_edge);
}

// case 1 kicked backwards (th1d = -12 rad/s) would start with foot2 stuck and pulling the
// platform with 1 942 N: it lifts off at t = 0, and the event says why
TEST(ContactInvariants, AStartWhoseFootWouldPullLiftsItOffAtTheStart) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml",
                    {"initial.qd.th1=-12", "initial.project=true", "simulation.end_time=0.3"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& first = r.events.front();
  EXPECT_EQ(first.time, 0.0);
  EXPECT_TRUE(first.at_start);
  EXPECT_EQ(first.contact, "foot2");
  EXPECT_EQ(first.kind, EventKind::LiftOff);
  EXPECT_LT(first.force[1], -1000.0);  // the pull the given modes would have needed
  EXPECT_NE(first.note.find("pulls"), std::string::npos) << first.note;
  EXPECT_EQ(r.trajectory.at(0, "foot2.mode"), static_cast<double>(ContactMode::Separated));
  expect_physical_contacts(file, r);
}

// a puck stuck on a platform that starts out accelerating at 2 mu_s g slips at once: the given
// stuck mode is outside the cone at t = 0
TEST(ContactInvariants, AStartOutsideTheConeSlipsAtTheStart) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/slip.yaml");
  const ScenarioFile kicked = load_scenario(
      std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/slip.yaml",
      {"base.x.profile={type: polynomial, coefficients: [0, 0, 5]}", "simulation.end_time=0.5"});
  const SimulationResult r = run(kicked.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  EXPECT_TRUE(r.events.front().at_start);
  EXPECT_EQ(r.events.front().kind, EventKind::SlipOnset);
  expect_physical_contacts(kicked, r);
  // the unkicked puck starts consistent: no event at the start
  const SimulationResult calm = run(file.scenario);
  ASSERT_FALSE(calm.events.empty());
  EXPECT_FALSE(calm.events.front().at_start);
}

// no mode set can hold at the start: feet marked separated at the platform's level arrive at
// 1 m/s (falling into it, separated; moving into it, held), an input error that names the
// contact and its fault
TEST(ContactInvariants, AStartWithNoConsistentModesIsAnInputErrorNamingTheContact) {
  // found while loading, so `sepdyn check` reports it too
  try {
    load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/drop.yaml",
                  {"initial.q.y=cos(pi/4) + 0.28", "initial.qd.y=-1"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no consistent contact modes"), std::string::npos) << what;
    EXPECT_NE(what.find("foot"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sepdyn
