// The base profiles are sampled once per time on a workspace (System::base_profiles_at): a
// workspace that evaluates one time over and over, another time in between, and then the first
// again holds, bit for bit, the base's coordinates, rates and accelerations a fresh workspace
// holds at each point, and the same derivative (to round-off: the sea heave's stance is
// redundant, and a workspace keeps the null space of its last redundant solve). On a
// prescribed sea heave (hundreds of harmonics) and on a servo tracking a heave (the servo's
// target is a profile too).

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

void expect_same_as_fresh(const std::string& example) {
  const ScenarioFile file = load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/" + example);
  const System& system = *file.scenario.system;
  const Eigen::VectorXd x0 = system.make_state(file.scenario.q0, file.scenario.qd0);
  Workspace shared = system.make_workspace();
  const struct {
    double t;
    double rate;  // added to every rate of the state: another point at the same time
  } points[] = {{0.3, 0.0}, {0.3, 1e-3}, {0.3, -2e-3}, {0.7, 0.0}, {0.3, 1e-3}, {0.3000001, 0.0}};
  for (const auto& p : points) {
    Eigen::VectorXd x = x0;
    const auto nd = static_cast<Eigen::Index>(system.dynamic_coordinates().size());
    x.segment(nd, nd).array() += p.rate;
    Eigen::VectorXd cached(x.size()), fresh(x.size());
    ASSERT_TRUE(system.derivative(p.t, x.data(), cached.data(), shared));
    Workspace once = system.make_workspace();
    ASSERT_TRUE(system.derivative(p.t, x.data(), fresh.data(), once));
    const double scale = fresh.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < x.size(); ++i)
      EXPECT_NEAR(cached[i], fresh[i], 1e-12 * scale) << example << " at t = " << p.t << ", " << i;
    EXPECT_EQ(shared.data.q, once.data.q) << example << " at t = " << p.t;
    EXPECT_EQ(shared.qdd_prescribed, once.qdd_prescribed) << example << " at t = " << p.t;
  }
}

TEST(BaseProfileCache, APrescribedSeaHeaveIsSampledAnewAtEachTime) {
  expect_same_as_fresh("deck/sea-heave.yaml");
}

TEST(BaseProfileCache, AServosTargetIsSampledAnewAtEachTime) {
  expect_same_as_fresh("separation/hop.yaml");
}

}  // namespace
}  // namespace sepdyn
