// A springboard's bounce (examples/diving/bounce.yaml): a rigid diver of mass m on a board tip of
// equivalent mass m_b and stiffness k, pressed A below the static deflection and released.
// Together they oscillate as one mass, x = -A cos(omega t), omega = sqrt(k / (m + m_b)); the
// diver's support m (g + x'') vanishes when x'' = -g, at t* = acos(-(m + m_b) g / (k A)) / omega,
// where the spring is at its natural length (with m_b = 0: the spring force vanishes). From there
// the diver flies ballistically from its take-off velocity A omega sin(omega t*).

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kM = 60.0, kMb = 5.0, kK = 5000.0, kG = 9.81, kA = 0.25, kFeet = 1.0;

TEST(Springboard, TheDiverTakesOffWhereTheSupportVanishesAndFliesBallistically) {
  const double omega = std::sqrt(kK / (kM + kMb));
  const double takeoff = std::acos(-(kM + kMb) * kG / (kK * kA)) / omega;
  const double speed = kA * omega * std::sin(omega * takeoff);
  const double deflection = (kM + kMb) * kG / kK;  // static, m
  const SimulationResult r =
      run(load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/diving/bounce.yaml").scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_EQ(r.events.size(), 2u);
  for (const ContactEvent& e : r.events) {
    EXPECT_EQ(e.kind, EventKind::LiftOff) << e.contact;
    EXPECT_NEAR(e.time, takeoff, 1e-6) << e.contact;
  }
  const Trajectory& tr = r.trajectory;
  double apex = -INFINITY, worst_before = 0.0, worst_flight = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time"), y = tr.at(i, "yd");
    apex = std::max(apex, y);
    if (t < takeoff) {
      // one mass on the spring
      worst_before =
          std::max(worst_before, std::abs(y - (kFeet - deflection - kA * std::cos(omega * t))));
    } else {
      // the soles leave the board at the spring's natural length, y = 0
      const double s = t - takeoff;
      worst_flight = std::max(worst_flight, std::abs(y - (kFeet + speed * s - 0.5 * kG * s * s)));
    }
  }
  EXPECT_LT(worst_before, 1e-6);
  EXPECT_LT(worst_flight, 1e-6);
  EXPECT_NEAR(apex, kFeet + speed * speed / (2.0 * kG), 2e-6);
}

}  // namespace
}  // namespace sepdyn
