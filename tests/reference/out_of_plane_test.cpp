// The loads a spinning plane puts normal to itself, against a hand derivation at the start of
// paper case 2 (at rest, betad = 0, betadd = pi: only Euler's load), and what they do to the
// friction cones when the cones must hold them (friction_check: total).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

// the torso's centre of mass at rho = 3, height cos(45) + 0.28; the legs' at rho = 3 +- a,
// a = 0.46 sin(45), height cos(45) - 0.46 cos(45); feet at rho = 3 +- sin(45)
TEST(OutOfPlane, Case2sEulerLoadsAtTheStartMatchTheHandDerivation) {
  const ScenarioFile file = load_scenario(example("paper/case2"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const double pi = std::numbers::pi, s45 = std::sin(pi / 4), a = 0.46 * s45;
  const double rho_t = 3, rho_2 = 3 + a, rho_3 = 3 - a;
  const double y_t = s45 + 0.28, y_leg = s45 - 0.46 * s45;
  const double force = pi * (50 * rho_t + 12 * rho_2 + 12 * rho_3);
  const double moment_axis =
      pi * (50 * rho_t * rho_t + 12 * rho_2 * rho_2 + 12 * rho_3 * rho_3 + 3.25 + 1.4 + 1.4);
  const double moment_radial = -pi * (50 * rho_t * y_t + 12 * (rho_2 + rho_3) * y_leg);
  // two feet at different radii: force and moment balance about the spin axis decide
  const double f_out = 3 + s45, f_in = 3 - s45;
  const double lateral2 = (moment_axis - f_in * force) / (f_out - f_in);
  const Trajectory& tr = r.trajectory;
  EXPECT_NEAR(tr.at(0, "lateral_load"), force, 1e-9 * force);
  EXPECT_NEAR(tr.at(0, "foot2.lateral"), lateral2, 1e-9 * force);
  EXPECT_NEAR(tr.at(0, "foot3.lateral"), force - lateral2, 1e-9 * force);
  EXPECT_NEAR(tr.at(0, "lateral_moment_radial"), moment_radial, 1e-9 * force);
  EXPECT_NEAR(tr.at(0, "lateral_moment_yaw"), 0.0, 1e-9 * force);
  // the supports' moment about the spin axis is the spin drive's torque
  EXPECT_NEAR(f_out * tr.at(0, "foot2.lateral") + f_in * tr.at(0, "foot3.lateral"),
              tr.at(0, "base.beta.drive"), 1e-9 * moment_axis);
  // the lateral load reaches about the body's weight
  EXPECT_GT(tr.at(0, "lateral_load"), 0.9 * 740);
}

// with the cones holding the lateral load too, case 2's foot2 starts outside its cone (its
// resultant needs mu = 1.31 > 1) and no mode set can hold: exit 2 naming the foot
TEST(OutOfPlane, WithTheTotalCheckCase2sOuterFootCannotHoldAtTheStart) {
  // found while loading, so `sepdyn check` reports it too
  try {
    load_scenario(example("paper/case2"), {"simulation.friction_check=total"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("case2.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("foot2"), std::string::npos) << what;
    EXPECT_NE(what.find("lateral"), std::string::npos) << what;
  }
  // with mu = 1.4 it holds, and the friction it needs is the resultant's
  const ScenarioFile rough =
      load_scenario(example("paper/case2"),
                    {"simulation.friction_check=total", "contacts[0].friction_static=1.4",
                     "contacts[0].friction_kinetic=1.4", "contacts[1].friction_static=1.4",
                     "contacts[1].friction_kinetic=1.4"});
  const SimulationResult r = run(rough.scenario);
  EXPECT_TRUE(r.completed) << r.error;
}

// the spin-up's inner foot, unloading, meets its cone with the ramp's Coriolis and Euler loads
// before its in-plane shear alone would: the run stops there and says why
TEST(OutOfPlane, WithTheTotalCheckTheSpinUpsInnerFootWouldSlipOutOfThePlane) {
  const ScenarioFile file =
      load_scenario(example("separation/spin-up"), {"simulation.friction_check=total"});
  const SimulationResult r = run(file.scenario);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("out of the plane"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("foot3"), std::string::npos) << r.error;
  EXPECT_LT(r.failed_at, 15.907);  // before the in-plane slip
  EXPECT_GT(r.trajectory.num_rows(), 1000u);
}

}  // namespace
}  // namespace sepdyn
