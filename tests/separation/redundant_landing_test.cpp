// A rigid box landing flat: its second corner touches down while the first is stuck, so the
// impact's stuck rows are redundant (four rows for the box's three motions). The plastic impact
// stops the box; both corners are then stuck (neither "slides" at zero speed against the other),
// and on a slope they share the shear by their normal forces, each at tan(slope).

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

TEST(RedundantLanding, ABoxLandingFlatSticksOnBothCornersAndStops) {
  const double slope = 0.1, lift = 0.05, w = 0.4, h = 0.2, m = 1.0, g = 9.81;
  // the box turned up by `lift` about its left corner, at rest
  const double cx = -w / 2 + (w / 2) * std::cos(lift) - (h / 2) * std::sin(lift);
  const double cy = (w / 2) * std::sin(lift) + (h / 2) * std::cos(lift);
  std::ostringstream s;
  s.precision(17);
  s << "subsystems:\n"
       "  - name: box\n"
       "    bodies: [{name: box, mass: "
    << m << ", inertia: " << m * (w * w + h * h) / 12
    << "}]\n"
       "    joints: [{type: floating, child: box, coordinates: [xb_, yb_, ab]}]\n"
       "    points: [{name: left, body: box, at: ["
    << -w / 2 << ", " << -h / 2 << "]}, {name: right, body: box, at: [" << w / 2 << ", " << -h / 2
    << "]}]\n"
       "world: {gravity: "
    << g
    << "}\n"
       "base: {tilt: {mode: prescribed, profile: {type: constant, value: "
    << slope
    << "}}}\n"
       "contacts:\n"
       "  - {name: left, at: ["
    << -w / 2
    << ", 0], friction_static: 2}\n"
       "  - {name: right, at: ["
    << w / 2
    << ", 0], friction_static: 2, mode: separated}\n"
       "initial: {q: {xb_: "
    << cx << ", yb_: " << cy << ", ab: " << lift
    << "}}\n"
       "simulation: {end_time: 1, output_interval: 0.01, integrator: cvode-bdf, rtol: 1e-10, "
       "atol: 1e-12, energy_accounting: true}\n";
  const ScenarioFile file = parse_scenario(s.str(), "landing.yaml");
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_EQ(r.events.size(), 2u);
  // the left corner takes part in the impact (an impulse, still stuck), the right one lands stuck
  // and the impact map itself chooses that (the redundant rows' least-norm impulses), rather than
  // a corner sliding at zero speed that a later search has to undo among several consistent sets
  for (const ContactEvent& e : r.events) {
    EXPECT_EQ(e.to, ContactMode::Stuck) << e.contact;
    EXPECT_NEAR(e.time, r.events[0].time, 1e-12);
    EXPECT_EQ(e.note, "") << e.contact;
  }
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "xb_d"), 0.0, 1e-9);
  EXPECT_NEAR(tr.at(last, "abd"), 0.0, 1e-9);
  for (const char* c : {"left", "right"}) {
    EXPECT_EQ(tr.at(last, std::string(c) + ".mode"), 0.0) << c;
    EXPECT_NEAR(tr.at(last, std::string(c) + ".shear") / tr.at(last, std::string(c) + ".normal"),
                std::tan(slope), 1e-6)
        << c;
  }
  // the whole kinetic energy at the landing is the impact's loss (plastic, both corners stuck)
  EXPECT_NEAR(tr.at(last, "impact_losses"), r.events[0].energy_lost, 1e-12);
  EXPECT_GT(r.events[0].energy_lost, 0.0);
  EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-8);
}

}  // namespace
}  // namespace sepdyn
