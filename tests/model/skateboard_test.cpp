// The frontal-plane skateboard (model/skateboard.hpp) against the hand derivation of
// docs/skateboard.md. With a rigid rider on a massless board, linearised about the upright run,
//   (I + m h^2) roll'' = (m g h - k - m h v^2 2 tan(lambda) / L) roll:
// the rider falls over below v_c = sqrt((m g h - k) L / (2 m h tan(lambda))) and sways at
// omega = sqrt((k + m h v^2 2 tan(lambda) / L - m g h) / (I + m h^2)) above it.

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/analysis/equilibrium.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/analysis/stability_along.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/io/analysis_json.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kM = 70.0, kH = 1.0, kI = 10.0, kK = 300.0, kL = 0.45, kG = 9.81;
const double kTanLambda = std::tan(45.0 * std::numbers::pi / 180.0);
const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/skateboard/critical-speed.yaml";

std::string speed(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "model.parameters.speed=%.17g", v);
  return text;
}

double omega(double v) {
  return std::sqrt((kK + kM * kH * v * v * 2.0 * kTanLambda / kL - kM * kG * kH) /
                   (kI + kM * kH * kH));
}

TEST(Skateboard, TheCriticalSpeedIsTheHandDerivations) {
  const double critical = std::sqrt((kM * kG * kH - kK) * kL / (2.0 * kM * kH * kTanLambda));
  EXPECT_NEAR(critical, 1.114883, 1e-6);
  ParameterAxis axis;
  axis.path = "model.parameters.speed";
  axis.from = 0.0;
  axis.to = 4.0;
  axis.count = 41;
  const StabilityAlong along = stability_along(
      [](double v) { return load_scenario(kFile, {speed(v)}).scenario; }, axis, 0.0);
  ASSERT_EQ(along.crossings.size(), 1u);
  EXPECT_NEAR(along.crossings[0].value, critical, 1e-6 * critical);
  EXPECT_TRUE(along.crossings[0].stabilising);
  EXPECT_EQ(along.crossings[0].kind, "divergence");
}

TEST(Skateboard, AboveItTheRollSwaysAtTheLinearFrequency) {
  for (const double v : {1.5, 2.0, 3.0}) {
    const Scenario s = load_scenario(kFile, {speed(v)}).scenario;
    const Equilibrium eq = find_equilibrium(s, 0.0);
    const Linearization lin = linearize(s, eq, 0.0, {});
    ASSERT_EQ(lin.eigenvalues.size(), 2);
    EXPECT_NEAR(std::abs(lin.eigenvalues[0].imag()), omega(v), 1e-6 * omega(v)) << v;
    EXPECT_NEAR(lin.eigenvalues[0].real(), 0.0, 1e-9) << "no damping, c = 0";
    // no actuators: B has no columns, and analysis.json writes a row of nothing per state
    EXPECT_EQ(lin.B.cols(), 0);
    EXPECT_EQ(matrix_json(lin.B).dump(), "[[],[]]");
  }
  // the run: a small lean sways with the period 2 pi / omega (upward zero crossings)
  const SimulationResult r =
      run(load_scenario(kFile, {speed(2.0), "initial.q.roll=0.001",
                                "simulation.output_interval=0.001", "simulation.end_time=20"})
              .scenario);
  ASSERT_TRUE(r.completed) << r.error;
  std::vector<double> ups;
  for (std::size_t i = 1; i < r.trajectory.num_rows(); ++i) {
    const double a = r.trajectory.at(i - 1, "roll"), b = r.trajectory.at(i, "roll");
    if (a < 0.0 && b >= 0.0) {
      const double ta = r.trajectory.at(i - 1, "time"), tb = r.trajectory.at(i, "time");
      ups.push_back(ta + (tb - ta) * a / (a - b));
    }
  }
  ASSERT_GE(ups.size(), 3u);
  const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega(2.0), 1e-5);
}

TEST(Skateboard, BelowItTheRiderFallsOverAndBadParametersAreNamed) {
  const SimulationResult r = run(
      load_scenario(kFile, {speed(0.5), "initial.q.roll=0.01", "simulation.end_time=2"}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_GT(std::abs(r.trajectory.at(r.trajectory.num_rows() - 1, "roll")), 0.1);
  EXPECT_THAT([] { load_scenario(kFile, {"model.parameters.truck_stiffness=-1"}); },
              ThrowsMessage<InputError>(HasSubstr("truck_stiffness")));
  EXPECT_THAT([] { load_scenario(kFile, {"model.parameters.pivot_angle=2"}); },
              ThrowsMessage<InputError>(HasSubstr("pivot_angle")));
  EXPECT_THAT([] { load_scenario(kFile, {"model.rider=biped"}); },
              ThrowsMessage<InputError>(HasSubstr("rider")));
}

}  // namespace
}  // namespace sepdyn
