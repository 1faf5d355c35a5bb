// The reduction study on paper case 1: the dynamic platform's errors against the prescribed one
// shrink monotonically as its inertia and servo gain grow, at the rate the servo predicts
// (the tracking error of a stiff servo falls as 1/gain), down to the prescribed run.

#include <cmath>

#include <gtest/gtest.h>

#include "sepdyn/study/reduction.hpp"

namespace sepdyn {
namespace {

const ReductionStudy& study() {
  static const ReductionStudy s = [] {
    ReductionGrid grid;
    grid.inertias = {1e1, 1e2, 1e3, 1e4};
    grid.gains = {1e4, 1e6, 1e8, 1e10};
    return compare_reduction(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml", {},
                             grid);
  }();
  return s;
}

const ReductionRow& row(double inertia, double gain) {
  for (const auto& r : study().rows) {
    if (r.inertia == inertia && r.gain == gain) return r;
  }
  throw std::logic_error("no such row");
}

TEST(Reduction, EveryDynamicRunCompletes) {
  ASSERT_EQ(study().rows.size(), 16u);
  for (const auto& r : study().rows)
    EXPECT_TRUE(r.completed) << r.inertia << " " << r.gain << ": " << r.error;
  EXPECT_EQ(study().base_coordinates, std::vector<std::string>{"beta"});
}

TEST(Reduction, ErrorsShrinkAsGainAndInertiaGrow) {
  const double inertias[] = {1e1, 1e2, 1e3, 1e4}, gains[] = {1e4, 1e6, 1e8, 1e10};
  for (double I : inertias) {
    for (int g = 0; g + 1 < 4; ++g) {
      EXPECT_LT(row(I, gains[g + 1]).max_angle_error, row(I, gains[g]).max_angle_error) << I;
      EXPECT_LT(row(I, gains[g + 1]).max_force_error, row(I, gains[g]).max_force_error) << I;
    }
  }
  for (double G : {1e4, 1e6}) {  // at higher gains the servo alone already pins the platform
    for (int i = 0; i + 1 < 4; ++i) {
      EXPECT_LT(row(inertias[i + 1], G).max_force_error, row(inertias[i], G).max_force_error) << G;
    }
  }
}

TEST(Reduction, TrackingErrorFallsAsOneOverTheGain) {
  // a servo of gain G against the body's reaction torque T holds the platform within ~T / G
  for (double I : {1e1, 1e4}) {
    const double slope = std::log10(row(I, 1e10).tracking_error / row(I, 1e8).tracking_error) / 2.0;
    EXPECT_NEAR(slope, -1.0, 0.1) << I;
  }
}

TEST(Reduction, TheLimitReproducesThePrescribedRun) {
  const ReductionRow& r = row(1e4, 1e10);
  // relative to the size of what is compared: th1 ~ 0.064 rad, the forces ~ 500 N
  EXPECT_LT(r.max_angle_error / 0.064, 1e-6);
  EXPECT_LT(r.max_force_error / 500.0, 1e-6);
}

}  // namespace
}  // namespace sepdyn
