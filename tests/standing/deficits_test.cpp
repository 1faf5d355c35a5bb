// The sensory deficits on one base motion (examples/standing/deficits.yaml): a rigid stance on a
// finite foot, on a platform tilted beta = 0.02 rad toes-up, under Peterka's sensory feedback.
// Each deficit changes the weights W (their sum) and w_p (proprioceptive), and with them the
// static lean phi in the world,
//   m_b g h sin(phi) = KP (W phi - w_p beta) + k (phi - beta),
// and the static centre of pressure, where the line of gravity through the whole centre of mass
// meets the sole: x_c - y_c tan(beta) in the platform's frame. A deficit whose static centre of
// pressure lies inside the foot settles there; one whose lies behind the heel loses the toe
// contact and falls.

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kBodyMass = 74.0, kFootMass = 1.0, kG = 9.81, kH = 0.83, kAnkleHeight = 0.08;
constexpr double kKp = 943.9, kStiffness = 60.0, kTilt = 0.02, kHeel = -0.06;
const std::string kFile = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/deficits.yaml";

struct Deficit {
  const char* name;
  double weights, proprioceptive;  // W and w_p after the deficit
};

// the static lean in the world on a floor tilted by `tilt` or accelerating at `accel` along
// the body's forward x, by Newton: the weight's and the inertial load's moment about the ankle,
// m_b h (g sin phi + a cos phi), against the channels' and the passive stiffness's
double static_lean(const Deficit& d, double tilt, double accel = 0.0) {
  double phi = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double f = kKp * (d.weights * phi - d.proprioceptive * tilt) + kStiffness * (phi - tilt) -
                     kBodyMass * kH * (kG * std::sin(phi) + accel * std::cos(phi));
    phi -= f / (kKp * d.weights + kStiffness -
                kBodyMass * kH * (kG * std::cos(phi) - accel * std::sin(phi)));
  }
  return phi;
}

// the static centre of pressure along the sole, the ankle at phi - tilt to the foot: where the
// resultant of the weight and the inertial load through the whole centre of mass meets the sole
double static_cop(double phi, double tilt, double accel = 0.0) {
  const double a = phi - tilt, m = kBodyMass + kFootMass;
  const double x = (kFootMass * 0.05 - kBodyMass * kH * std::sin(a)) / m;
  const double y = (kFootMass * 0.03 + kBodyMass * (kAnkleHeight + kH * std::cos(a))) / m;
  return x - y * (std::tan(tilt) + accel / kG);
}

SimulationResult run_with(const std::string& file, const char* deficit) {
  std::vector<std::string> sets = {
      "controller.channels.vestibular.noise.psd=1e-300",
      std::string("controller.deficit=") + (deficit[0] ? deficit : "[]")};
  return run(load_scenario(file, sets).scenario);
}

bool lost(const SimulationResult& r, const char* contact) {
  for (const ContactEvent& e : r.events) {
    if (e.contact == contact && e.to == ContactMode::Separated) return true;
  }
  return false;
}

TEST(Deficits, EachSettlesAtItsStaticLeanOrFallsWhereTheStaticCopLeavesTheFoot) {
  const Deficit deficits[] = {{"", 1.0, 0.7},
                              {"vestibular-loss", 0.9, 0.7},
                              {"eyes-closed", 0.8, 0.7},
                              {"slowed-reflexes", 1.0, 0.7},
                              {"neuropathy", 0.65, 0.35}};
  int falls = 0;
  for (const Deficit& d : deficits) {
    const double phi = static_lean(d, kTilt), cop = static_cop(phi, kTilt);
    const SimulationResult r = run_with(kFile, d.name);
    ASSERT_TRUE(r.completed) << d.name << ": " << r.error;
    const Trajectory& tr = r.trajectory;
    const std::size_t last = tr.num_rows() - 1;
    if (cop > kHeel) {
      EXPECT_TRUE(r.stopped_by.empty()) << d.name << " should stand: " << r.stopped_by;
      const double lean = kTilt + tr.at(last, "thf") + tr.at(last, "ankle");
      EXPECT_NEAR(lean, phi, 2e-5) << d.name;
      EXPECT_NEAR(tr.at(last, "foot.cop"), cop, 2e-5) << d.name;
      EXPECT_GT(tr.at(last, "toe.normal"), 0.0) << d.name;
    } else {
      ++falls;
      EXPECT_FALSE(r.stopped_by.empty()) << d.name << " should fall";
      bool toe_lost = false;
      for (const ContactEvent& e : r.events)
        toe_lost |= e.contact == "toe" && e.to == ContactMode::Separated;
      EXPECT_TRUE(toe_lost) << d.name;
    }
  }
  EXPECT_EQ(falls, 1) << "only neuropathy's static centre of pressure lies behind the heel";
}

// examples/standing/vehicle-braking.yaml: the same person on a level vehicle floor that brakes at
// 0.3 m/s^2 from the start. The inertial load leans the body forwards; the floor's friction
// carries m a in all, and the deficit that softens the stance most (neuropathy) tips onto its
// toe and falls forwards.
TEST(Deficits, OnABrakingVehicleEachLeansToItsStaticAngleOrFallsForwards) {
  const std::string file =
      std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/vehicle-braking.yaml";
  constexpr double kFloor = -0.3, kToe = 0.20;  // m/s^2: the floor's acceleration along x
  const Deficit deficits[] = {
      {"", 1.0, 0.7}, {"eyes-closed", 0.8, 0.7}, {"neuropathy", 0.65, 0.35}};
  for (const Deficit& d : deficits) {
    const double phi = static_lean(d, 0.0, kFloor), cop = static_cop(phi, 0.0, kFloor);
    const SimulationResult r = run_with(file, d.name);
    ASSERT_TRUE(r.completed) << d.name << ": " << r.error;
    const Trajectory& tr = r.trajectory;
    const std::size_t last = tr.num_rows() - 1;
    if (cop < kToe) {
      EXPECT_TRUE(r.stopped_by.empty()) << d.name << " should stand: " << r.stopped_by;
      EXPECT_LT(phi, 0.0) << "a forward lean";
      EXPECT_NEAR(tr.at(last, "thf") + tr.at(last, "ankle"), phi, 2e-5) << d.name;
      EXPECT_NEAR(tr.at(last, "foot.cop"), cop, 2e-5) << d.name;
      // the floor's friction decelerates the whole person with the floor
      EXPECT_NEAR(tr.at(last, "heel.shear") + tr.at(last, "toe.shear"),
                  (kBodyMass + kFootMass) * kFloor, 1e-3)
          << d.name;
    } else {
      EXPECT_EQ(std::string(d.name), "neuropathy");
      EXPECT_FALSE(r.stopped_by.empty()) << d.name << " should fall";
      EXPECT_TRUE(lost(r, "heel")) << d.name << " tips onto its toe";
    }
  }
}

}  // namespace
}  // namespace sepdyn
