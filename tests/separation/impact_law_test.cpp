// The impact law against closed forms: Newton's restitution (a bouncing puck's apexes and its
// losses), Coulomb friction in the impulse (an oblique landing slides on with its tangential
// speed cut by mu times the normal impulse, or sticks when that would reverse it), and
// simultaneous impacts that never make energy.

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

// a puck of 2 kg (its centre of mass at its contact point: it cannot tip) above a still floor
ScenarioFile puck(double height, double vx, double vy, double mu, double e, double end = 2.0) {
  const std::string text =
      "name: puck\n"
      "model:\n"
      "  name: puck\n"
      "  gravity: 10\n"
      "  bodies:\n"
      "    - {name: puck, mass: 2, inertia: 0.01}\n"
      "  joints:\n"
      "    - {type: floating, child: puck, coordinates: [x, y, th]}\n"
      "  points:\n"
      "    - {name: bottom, body: puck, at: [0, 0]}\n"
      "contacts:\n"
      "  - {name: bottom, point: bottom, at: [0, 0], mode: separated, "
      "friction_static: " +
      std::to_string(mu) + ", friction_kinetic: " + std::to_string(mu) +
      ", restitution: " + std::to_string(e) +
      "}\n"
      "initial:\n"
      "  q: {x: 0, y: " +
      std::to_string(height) + ", th: 0}\n  qd: {x: " + std::to_string(vx) +
      ", y: " + std::to_string(vy) +
      ", th: 0}\n"
      "simulation: {end_time: " +
      std::to_string(end) +
      ", output_interval: 0.001, integrator: cvode-adams, rtol: 1e-10, "
      "atol: 1e-12}\n";
  return parse_scenario(text, "puck.yaml", {});
}

TEST(ImpactLaw, APuckBouncesToESquaredItsHeightAndLosesTheRest) {
  const double h = 0.2, e = 0.6, g = 10.0, m = 2.0;
  const ScenarioFile f = puck(h, 0.0, 0.0, 0.5, e, 0.9);
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_GE(r.events.size(), 2u);
  const double t1 = std::sqrt(2 * h / g), v1 = g * t1;
  EXPECT_NEAR(r.events[0].time, t1, 1e-8);
  EXPECT_EQ(r.events[0].kind, EventKind::Impact);  // it takes an impulse and leaves at once
  EXPECT_NEAR(r.events[0].impulse[1], m * (1 + e) * v1, 1e-8);
  EXPECT_NEAR(r.events[0].energy_lost, 0.5 * m * v1 * v1 * (1 - e * e), 1e-8);
  // the second landing after a flight of 2 e v1 / g
  EXPECT_NEAR(r.events[1].time, t1 + 2 * e * v1 / g, 1e-7);
  // the apex between them: e^2 h
  const Trajectory& tr = r.trajectory;
  double apex = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    if (tr.at(i, "time") > t1 && tr.at(i, "time") < r.events[1].time)
      apex = std::max(apex, tr.at(i, "y"));
  }
  EXPECT_NEAR(apex, e * e * h, 1e-5);  // sampled every 1 ms near a flat top
}

// arriving at (2, -1) m/s with mu = 0.2 (released a micrometre above the floor): the normal
// impulse m * 1 stops the fall, friction takes mu m = 0.4 N s of the 4 N s of tangential
// momentum: it slides on at 1.8 m/s, then decelerates at mu g
TEST(ImpactLaw, AnObliqueLandingSlidesOnWithCoulombsImpulse) {
  const ScenarioFile f = puck(1e-6, 2.0, -1.0, 0.2, 0.0, 0.01);
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& land = r.events.front();
  EXPECT_EQ(land.to, ContactMode::Sliding);
  const double vy = std::sqrt(1.0 + 2 * 10 * 1e-6);  // the micrometre's fall
  EXPECT_NEAR(land.impulse[1], 2.0 * vy, 1e-9);
  EXPECT_NEAR(land.impulse[0], -0.2 * 2.0 * vy, 1e-9);
  const double after = 2.0 - 0.2 * vy;
  EXPECT_NEAR(r.trajectory.at(1, "xd"), after - 0.2 * 10 * (0.001 - land.time), 1e-9);
  EXPECT_NEAR(land.energy_lost, 0.5 * 2 * (4 + vy * vy) - 0.5 * 2 * after * after, 1e-9);
}

// with mu = 5 the sliding impulse would turn the slip back (5 N s of friction against 4 N s of
// momentum): the impulse sticks it instead, inside its cone
TEST(ImpactLaw, ALandingWhoseFrictionWouldReverseTheSlipSticks) {
  const ScenarioFile f = puck(1e-6, 2.0, -1.0, 5.0, 0.0, 0.01);
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  const ContactEvent& land = r.events.front();
  EXPECT_EQ(land.to, ContactMode::Stuck);
  EXPECT_NEAR(land.impulse[0], -4.0, 1e-9);
  EXPECT_NEAR(r.trajectory.at(1, "xd"), 0.0, 1e-9);
  EXPECT_NEAR(land.energy_lost, 0.5 * 2 * (4 + 1 + 2 * 10 * 1e-6), 1e-9);  // all of it
}

// every impact of a run dissipates, sliding or sticking, with restitution or without
TEST(ImpactLaw, NoImpactGainsEnergy) {
  for (double mu : {0.0, 0.2, 1.0, 5.0}) {
    for (double e : {0.0, 0.5, 1.0}) {
      const ScenarioFile f = puck(0.1, 1.5, 0.0, mu, e, 1.0);
      const SimulationResult r = run(f.scenario);
      ASSERT_TRUE(r.completed) << r.error << " mu " << mu << " e " << e;
      for (const ContactEvent& ev : r.events) EXPECT_GE(ev.energy_lost, -1e-12);
      const auto res = r.trajectory.series("energy_residual");
      for (double v : res) ASSERT_LT(std::abs(v), 1e-6) << "mu " << mu << " e " << e;
    }
  }
}

TEST(ImpactLaw, ARestitutionOutsideZeroToOneIsRejected) {
  EXPECT_THROW(puck(0.1, 0, 0, 0.5, 1.5), InputError);
  EXPECT_THROW(puck(0.1, 0, 0, 0.5, -0.1), InputError);
}

}  // namespace
}  // namespace sepdyn
