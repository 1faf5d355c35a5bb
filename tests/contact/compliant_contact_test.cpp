// The compliant contact as an independent cross-check of the rigid one: as the stiffness grows
// (critically damped, c = 2 sqrt(k m) for the half body a foot carries) the drop's impact loss
// tends to the plastic map's M g h, and the forces and the inner foot's lift-off in a spin-up to
// 2 rad/s tend to the rigid run's. The compliant runs balance their energy too, the springs'
// store counted in E.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

std::string example(const std::string& name) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

std::vector<std::string> compliant_feet(double k) {
  const std::string law = "{stiffness: " + std::to_string(k) +
                          ", damping: " + std::to_string(2 * std::sqrt(k * 37.0)) + "}";
  return {"contacts[0].compliance=" + law, "contacts[1].compliance=" + law};
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(CompliantContact, TheDropsLossTendsToThePlasticImpactsAsTheStiffnessGrows) {
  const double plastic = 74 * 10 * 0.05;  // M g h, the rigid run's loss
  double previous = INFINITY;
  for (const double k : {1e5, 1e6, 1e7}) {
    auto sets = compliant_feet(k);
    sets.push_back("simulation.end_time=0.4");
    const ScenarioFile f = load_scenario(example("separation/drop"), sets);
    const SimulationResult r = run(f.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const Trajectory& tr = r.trajectory;
    const double lost = tr.at(tr.num_rows() - 1, "friction_dissipation");
    const double error = std::abs(lost - plastic);
    EXPECT_LT(error, previous) << k;
    previous = error;
    EXPECT_LT(max_abs(tr.series("energy_residual")), 1e-5) << k;
    EXPECT_NEAR(tr.at(tr.num_rows() - 1, "foot2.normal") + tr.at(tr.num_rows() - 1, "foot3.normal"),
                740.0, 1e-2);  // at rest on the springs by 0.4 s
  }
  EXPECT_LT(previous, 0.05);  // J, of 37 at k = 1e7 N/m
}

// the inner foot's normal force crossing zero, from the samples
double first_unloading(const Trajectory& tr, const std::string& column) {
  for (std::size_t i = 1; i < tr.num_rows(); ++i) {
    const double a = tr.at(i - 1, column), b = tr.at(i, column);
    if (a > 0.0 && b <= 0.0) {
      const double ta = tr.at(i - 1, "time"), tb = tr.at(i, "time");
      return ta + (tb - ta) * a / (a - b);
    }
  }
  return NAN;
}

TEST(CompliantContact, ASpinUpsForcesAndLiftOffTendToTheRigidRuns) {
  const std::vector<std::string> ramp = {
      "base.spin.profile={type: smooth_ramp, of: rate, from: 0, to: 2, start: 0, duration: 2}",
      "simulation.end_time=1.6", "simulation.output_interval=0.001"};
  const ScenarioFile rigid_file = load_scenario(example("separation/spin-up"), ramp);
  const SimulationResult rigid = run(rigid_file.scenario);
  ASSERT_TRUE(rigid.completed) << rigid.error;
  double lift_off = NAN;
  for (const auto& e : rigid.events) {
    if (e.contact == "foot3" && e.kind == EventKind::LiftOff) lift_off = e.time;
  }
  ASSERT_TRUE(std::isfinite(lift_off));
  const std::size_t at_1s = 1000;
  ASSERT_NEAR(rigid.trajectory.at(at_1s, "time"), 1.0, 1e-12);
  double previous_force = INFINITY, previous_time = INFINITY;
  for (const double k : {1e5, 1e6, 1e7}) {
    auto sets = ramp;
    for (const auto& s : compliant_feet(k)) sets.push_back(s);
    // standing on the springs' static compression
    sets.push_back("initial.q.y=cos(pi/4) + 0.28 - 370/" + std::to_string(k));
    const ScenarioFile f = load_scenario(example("separation/spin-up"), sets);
    const SimulationResult r = run(f.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    double force_error = 0.0;
    for (const char* c : {"foot2.normal", "foot2.shear", "foot3.normal", "foot3.shear"}) {
      force_error = std::max(force_error,
                             std::abs(r.trajectory.at(at_1s, c) - rigid.trajectory.at(at_1s, c)));
    }
    const double time_error = std::abs(first_unloading(r.trajectory, "foot3.normal") - lift_off);
    EXPECT_LT(force_error, previous_force) << k;
    EXPECT_LE(time_error, previous_time + 1e-4) << k;  // within a sample's resolution
    previous_force = force_error;
    previous_time = time_error;
  }
  EXPECT_LT(previous_force, 0.1);  // N, of 490 at k = 1e7 N/m
  EXPECT_LT(previous_time, 2e-3);  // s
}

TEST(CompliantContact, BadLawsAreRejectedWithTheField) {
  EXPECT_THROW(
      load_scenario(example("separation/drop"), {"contacts[0].compliance={stiffness: -1}"}),
      InputError);
  try {
    load_scenario(example("separation/drop"),
                  {"contacts[0].compliance={stiffness: 1e5, damping: -2}"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damping"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sepdyn
