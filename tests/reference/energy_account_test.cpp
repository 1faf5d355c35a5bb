// The work-energy account: in every example the energy changes by exactly the work done on the
// bodies less what friction, dampers and impacts dissipate (the residual stays at the solver's
// tolerance); and its entries against hand derivations: the spin drive's torque at the start of
// paper case 2, the friction dissipated by the slipping puck, the drop's impact loss, the sprung
// cart's spring load.

#include <cmath>
#include <filesystem>
#include <numbers>

#include "support/example_files.hpp"
#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// every example, with `overrides` (--set values), balances its energy at every sample
void expect_every_example_balances(const std::vector<std::string>& overrides) {
  int checked = 0;
  for (const std::string& path : test::example_scenarios()) {
    const ScenarioFile file = load_scenario(path, overrides);
    const SimulationResult r = run(file.scenario);
    ASSERT_TRUE(r.completed) << path << ": " << r.error;
    const Trajectory& tr = r.trajectory;
    // the scale of the balance: the largest energy or work in it
    const double scale =
        std::max({1.0, max_abs(tr.series("energy")), max_abs(tr.series("work_drive")),
                  max_abs(tr.series("work_actuators")), max_abs(tr.series("impact_losses"))});
    const auto residual = tr.series("energy_residual");
    EXPECT_LT(max_abs(residual), 1e-6 * scale) << path;
    // dissipation only grows
    const auto friction = tr.series("friction_dissipation");
    const auto impacts = tr.series("impact_losses");
    for (std::size_t i = 1; i < tr.num_rows(); ++i) {
      ASSERT_GE(friction[i] - friction[i - 1], -1e-7 * scale) << path << " row " << i;
      ASSERT_GE(impacts[i] - impacts[i - 1], 0.0) << path << " row " << i;
    }
    // the impacts' losses are the events' (Kelvin) losses; each record of one impact carries
    // the whole impact's loss
    double lost = 0.0, last_impact = -1.0;
    for (const ContactEvent& ev : r.events) {
      if (ev.energy_lost > 0.0 && ev.time != last_impact) lost += ev.energy_lost;
      if (ev.energy_lost > 0.0) last_impact = ev.time;
    }
    EXPECT_NEAR(impacts.back(), lost, 1e-9 * scale) << path;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(EnergyAccount, EveryExampleBalancesItsEnergyAtEverySample) {
  expect_every_example_balances({});
}

// BDF with sepdyn's unit-scaled Jacobian (docs/simulation.md) on every example; the others
// ignore the setting
TEST(EnergyAccount, EveryExampleBalancesItsEnergyWithTheUnitScaledJacobian) {
  expect_every_example_balances({"simulation.jacobian=unit-scaled"});
}

// at t = 0 of case 2 the body is at rest in the spinning plane and betad = sin(pi t) gives
// betad = 0, betadd = pi: the drive only accelerates the body's moment of inertia about the
// axis, sum m_i (r + x_i)^2 + sum I_i (legs' centres of mass at x = +-0.46 sin(pi/4))
TEST(EnergyAccount, Case2sSpinDriveStartsWithTheBodysInertiaTimesBetadd) {
  const ScenarioFile file = load_scenario(example("paper/case2"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const double arm = 0.46 * std::sin(std::numbers::pi / 4);
  const double inertia =
      50 * 9 + 12 * (3 + arm) * (3 + arm) + 12 * (3 - arm) * (3 - arm) + 3.25 + 1.4 + 1.4;
  EXPECT_NEAR(r.trajectory.at(0, "base.beta.drive"), inertia * std::numbers::pi, 1e-9 * inertia);
  // and then the work it does is the energy the body gains, less the hip torques' work
  const std::size_t last = r.trajectory.num_rows() - 1;
  EXPECT_NEAR(r.trajectory.at(last, "energy") - r.trajectory.at(0, "energy"),
              r.trajectory.at(last, "work_drive") + r.trajectory.at(last, "work_actuators"),
              1e-6 * 1000);
}

// the puck slips at t = 6 s and slides with slip speed u + u^2/4 (u = t - 6) against kinetic
// friction mu_k m g: dissipated mu_k m g (u^2/2 + u^3/12), 10.667 J at t = 8 s
TEST(EnergyAccount, TheSlippingPuckDissipatesCoulombsWork) {
  const ScenarioFile file = load_scenario(example("separation/slip"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double u = std::max(0.0, tr.at(i, "time") - 6.0);
    ASSERT_NEAR(tr.at(i, "friction_dissipation"), 0.2 * 2 * 10 * (u * u / 2 + u * u * u / 12), 1e-6)
        << tr.at(i, "time");
  }
}

TEST(EnergyAccount, TheDropLosesMghInItsImpact) {
  const ScenarioFile file = load_scenario(example("separation/drop"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const std::size_t last = r.trajectory.num_rows() - 1;
  EXPECT_NEAR(r.trajectory.at(last, "impact_losses"), 74 * 10 * 0.05, 1e-5);
}

// the sprung cart comes to rest where its spring holds the body's centrifugal load: the body
// pushes the cart with stiffness x_b
TEST(EnergyAccount, TheCartCarriesTheBodysLoadOnItsSpring) {
  const ScenarioFile file = load_scenario(example("analysis/cart"));
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const std::size_t last = r.trajectory.num_rows() - 1;
  const double xb = r.trajectory.at(last, "xb");
  EXPECT_NEAR(xb, 0.04525, 1e-5);
  EXPECT_NEAR(r.trajectory.at(last, "base.xb.reaction"), 5000 * xb, 1e-3);
  EXPECT_NEAR(r.trajectory.at(last, "base.xb.drive"), 0.0, 1e-12);  // no servo
  EXPECT_GT(r.trajectory.at(last, "damping_dissipation"), 0.0);
}

// the account rides along: the motion with it agrees with the motion without it
TEST(EnergyAccount, TheAccountDoesNotChangeTheMotion) {
  const ScenarioFile with = load_scenario(example("paper/case2"));
  const ScenarioFile without =
      load_scenario(example("paper/case2"), {"simulation.energy_accounting=false"});
  const SimulationResult a = run(with.scenario), b = run(without.scenario);
  ASSERT_EQ(a.trajectory.num_rows(), b.trajectory.num_rows());
  EXPECT_FALSE(b.trajectory.names().back() == "energy_residual");
  for (std::size_t i = 0; i < a.trajectory.num_rows(); ++i) {
    ASSERT_NEAR(a.trajectory.at(i, "th1"), b.trajectory.at(i, "th1"), 1e-7);
    ASSERT_NEAR(a.trajectory.at(i, "foot2.normal"), b.trajectory.at(i, "foot2.normal"), 1e-4);
  }
}

}  // namespace
}  // namespace sepdyn
