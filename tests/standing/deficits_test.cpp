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

// the static lean in the world, by Newton
double static_lean(const Deficit& d) {
  double phi = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double f = kKp * (d.weights * phi - d.proprioceptive * kTilt) +
                     kStiffness * (phi - kTilt) - kBodyMass * kG * kH * std::sin(phi);
    phi -= f / (kKp * d.weights + kStiffness - kBodyMass * kG * kH * std::cos(phi));
  }
  return phi;
}

// the static centre of pressure along the sole, the ankle at a = phi - beta to the foot
double static_cop(double phi) {
  const double a = phi - kTilt, m = kBodyMass + kFootMass;
  const double x = (kFootMass * 0.05 - kBodyMass * kH * std::sin(a)) / m;
  const double y = (kFootMass * 0.03 + kBodyMass * (kAnkleHeight + kH * std::cos(a))) / m;
  return x - y * std::tan(kTilt);
}

SimulationResult run_with(const char* deficit) {
  std::vector<std::string> sets = {"controller.channels.vestibular.noise.psd=1e-300"};
  if (deficit[0]) sets.push_back(std::string("controller.deficit=") + deficit);
  return run(load_scenario(kFile, sets).scenario);
}

TEST(Deficits, EachSettlesAtItsStaticLeanOrFallsWhereTheStaticCopLeavesTheFoot) {
  const Deficit deficits[] = {{"", 1.0, 0.7},
                              {"vestibular-loss", 0.9, 0.7},
                              {"eyes-closed", 0.8, 0.7},
                              {"slowed-reflexes", 1.0, 0.7},
                              {"neuropathy", 0.65, 0.35}};
  int falls = 0;
  for (const Deficit& d : deficits) {
    const double phi = static_lean(d), cop = static_cop(phi);
    const SimulationResult r = run_with(d.name);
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

}  // namespace
}  // namespace sepdyn
