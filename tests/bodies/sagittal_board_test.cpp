// The skateboard in the sagittal plane: a board on two wheel bodies rolling on the ground with
// rolling resistance, a rider on it through heel and toe contacts, its ankle prescribed.
// - kick-turn.yaml: the rider leans back on the tail; the front wheel's support vanishes where
//   the statics say, when the whole centre of mass is over the rear wheel's contact (the lean's
//   own inertia shifts it by m a h / (M g), which falls as 1 / T^2 for a lean over T seconds);
// - pump.yaml: the rider sways; with no rolling resistance nothing pushes the system along the
//   ground but the wheels' spin inertia, so M dx_com + 2 (I_w / R^2) dx_board = 0 from rest;
//   with it, the two wheels of the rigid board are held or roll together, and the work-energy
//   account closes;
// - biped-rider.yaml: the paper biped on the board rights its torso; the same momentum balance
//   holds, and the energy account closes.

#include <cmath>
#include <string>
#include <vector>

#include "support/trajectory_at.hpp"
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using test::at_time;

struct Lift {
  double time = NAN, offset = NAN;  // the centre of mass behind the rear contact, m
};

Lift front_lift_off(double duration) {
  const std::string d = std::to_string(duration);
  const ScenarioFile file = load_scenario(
      std::string(SEPDYN_SOURCE_DIR) + "/examples/skateboard/kick-turn.yaml",
      {"subsystems[1].joints[1].drive.ankle.profile.duration=" + d, "simulation.end_time=" + d});
  const SimulationResult r = run(file.scenario);
  EXPECT_TRUE(r.completed) << r.error;
  Lift out;
  for (const ContactEvent& e : r.events) {
    if (e.contact != "front" || e.kind != EventKind::LiftOff) continue;
    const Trajectory& tr = r.trajectory;
    const double th = at_time(tr, "thd", e.time);
    // the rear wheel's centre, and so its contact with the flat ground, in the plane
    const double rear = at_time(tr, "xd", e.time) - 0.225 * std::cos(th) + 0.07 * std::sin(th);
    out.time = e.time;
    out.offset = rear - at_time(tr, "com_x", e.time);
    // the wheel stays on the ground, the board keeps its energy account
    EXPECT_EQ(at_time(tr, "rear.mode", e.time), 0.0);
    EXPECT_NEAR(tr.at(tr.num_rows() - 1, "energy_residual"), 0.0, 1e-6);
    break;
  }
  return out;
}

TEST(KickTurn, TheFrontWheelLiftsWhenTheCentreOfMassPassesOverTheRearContact) {
  const Lift slow = front_lift_off(8.0), slower = front_lift_off(16.0);
  ASSERT_TRUE(std::isfinite(slow.time));
  ASSERT_TRUE(std::isfinite(slower.time));
  // seen: 0.23 mm at 8 s; the statics' limit is approached as the lean's inertia vanishes
  EXPECT_LT(std::abs(slow.offset), 5e-4);
  EXPECT_LT(std::abs(slower.offset), std::abs(slow.offset) / 3.0);
}

// Nothing outside pushes along the ground but the wheels' spin inertia: M dx_com + 2 (I_w / R^2)
// dx_board = 0 from rest at every sample (to 1e-7 kg m). Returns the board's largest travel.
double board_travel_with_momentum_balanced(const Trajectory& tr, double mass, double spin) {
  double travel = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double board = tr.at(i, "xd") - tr.at(0, "xd");
    EXPECT_NEAR(mass * (tr.at(i, "com_x") - tr.at(0, "com_x")) + spin * board, 0.0, 1e-7)
        << tr.at(i, 0);
    travel = std::max(travel, std::abs(board));
  }
  return travel;
}

ScenarioFile pump(std::vector<std::string> sets = {}) {
  return load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/skateboard/pump.yaml", sets);
}

TEST(Pump, WithoutRollingResistanceTheCentreOfMassStaysButForTheWheelsSpin) {
  const SimulationResult r =
      run(pump({"contacts[0].wheel.rolling_resistance=0", "contacts[1].wheel.rolling_resistance=0"})
              .scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  // every mass (deck 2, wheels 0.2 each, rider 75) and the wheels' I / R^2 = m_w / 2 each
  const double mass = 2.0 + 0.4 + 75.0, spin = 2 * 0.2 / 2;
  EXPECT_GT(board_travel_with_momentum_balanced(tr, mass, spin), 0.01)
      << "the feet's shear drives the board";
}

TEST(Pump, TheBoardsTwoWheelsRollTogetherAndTheEnergyAccountCloses) {
  const ScenarioFile file = pump();
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    ASSERT_EQ(tr.at(i, "rear.roll"), tr.at(i, "front.roll")) << tr.at(i, 0);
    ASSERT_NEAR(tr.at(i, "spin_reard"), tr.at(i, "spin_frontd"), 1e-9) << tr.at(i, 0);
    // each wheel's moment at most its bound, c R N
    for (const char* w : {"rear", "front"}) {
      const std::string c(w);
      EXPECT_LE(std::abs(tr.at(i, c + ".rolling_moment")),
                0.005 * 0.03 * tr.at(i, c + ".normal") + 1e-9)
          << c << " at " << tr.at(i, 0);
    }
  }
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_GT(tr.at(last, "friction_dissipation"), 0.1);
  EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-6);
}

// The rider's heel and toe, both stuck on one rigid foot, hold its slip twice: the motion
// fixes their total shear, not its split. The split follows the normal forces (the same
// shear-to-normal ratio at both), at every sample. The wheels' rolling resistance makes the
// solve's matrix unsymmetric, whose LU once missed the redundancy at the start and put every
// shear on the heel.
TEST(Pump, TheRidersHeelAndToeShareTheShearAsTheirNormalForces) {
  const SimulationResult r = run(pump({"simulation.end_time=1"}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  int both_down = 0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    if (tr.at(i, "heel.mode") != 0 || tr.at(i, "toe.mode") != 0) continue;  // both stuck
    ++both_down;
    const double heel = tr.at(i, "heel.shear") / tr.at(i, "heel.normal");
    const double toe = tr.at(i, "toe.shear") / tr.at(i, "toe.normal");
    // (to 1e-6 of it: the unsymmetric path finds the null space from S'S, whose condition is
    // S's squared)
    EXPECT_NEAR(heel, toe, 1e-6 * std::abs(toe)) << "at " << tr.at(i, 0);
  }
  EXPECT_EQ(both_down, static_cast<int>(tr.num_rows()));
}

TEST(BipedRider, ThePaperBipedRightsItsTorsoAndTheBoardRollsAsMomentumSays) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/skateboard/biped-rider.yaml");
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty()) << "both feet and both wheels stay down";
  const Trajectory& tr = r.trajectory;
  // every mass (deck 2, wheels 0.2 each, the biped 50 + 12 + 12) and the wheels' I / R^2
  const double mass = 2.0 + 0.4 + 74.0, spin = 2 * 0.2 / 2;
  EXPECT_GT(board_travel_with_momentum_balanced(tr, mass, spin), 0.005)
      << "the torso's swing drives the board through the feet";
  for (std::size_t i = 0; i < tr.num_rows(); ++i)
    EXPECT_NEAR(tr.at(i, "energy_residual"), 0.0, 1e-6);
  // the hip PD has righted the torso
  EXPECT_NEAR(tr.at(tr.num_rows() - 1, "rider/th1"), 0.0, 1e-3);
}

}  // namespace
}  // namespace sepdyn
