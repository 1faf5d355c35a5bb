// Irregular seas (model/sea_spectrum.hpp): the synthesised surface's significant height, its
// reproducibility from the seed, and a deck that heaves with it carrying a person's weight and
// the heave's inertial load (examples/deck/sea-heave.yaml).

#include "sepdyn/model/sea_spectrum.hpp"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// 4 standard deviations of the elevation over one whole repeat of the synthesised record
double four_sigma(const SeaState& sea) {
  const MotionProfile eta = sea_elevation(sea);
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  const double dw = (sea.high - sea.low) * wp / sea.components;
  const double record = 2.0 * std::numbers::pi / dw;
  const int n = 20000;
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = eta.sample(record * i / n).value;
    sum += v;
    squares += v * v;
  }
  const double mean = sum / n;
  return 4.0 * std::sqrt(squares / n - mean * mean);
}

TEST(SeaSpectrum, FourStandardDeviationsOfTheSurfaceAreTheSignificantHeight) {
  for (const double gamma : {1.0, 3.3, 7.0}) {
    for (const double hs : {0.5, 1.0, 4.0}) {
      SeaState sea;
      sea.significant_height = hs;
      sea.peak_period = 4.3 * std::sqrt(hs);
      sea.gamma = gamma;
      EXPECT_NEAR(four_sigma(sea), hs, 0.03 * hs) << "gamma " << gamma << ", hs " << hs;
    }
  }
}

TEST(SeaSpectrum, TheSpectrumPeaksAtThePeakFrequencyAndTheSeedFixesTheSea) {
  SeaState sea;
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  EXPECT_GT(jonswap_density(sea, wp), jonswap_density(sea, 0.97 * wp));
  EXPECT_GT(jonswap_density(sea, wp), jonswap_density(sea, 1.03 * wp));
  const MotionProfile a = sea_elevation(sea), b = sea_elevation(sea);
  SeaState other = sea;
  other.seed = 2;
  const MotionProfile c = sea_elevation(other);
  bool differs = false;
  for (double t = 0.0; t < 100.0; t += 0.37) {
    const ProfileSample x = a.sample(t), y = b.sample(t);
    EXPECT_EQ(x.value, y.value);  // bit-identical
    EXPECT_EQ(x.acceleration, y.acceleration);
    differs |= std::abs(c.sample(t).value - x.value) > 1e-3;
  }
  EXPECT_TRUE(differs) << "another seed, another sea";
  // the rate and the acceleration are the elevation's derivatives
  const double t = 12.3, h = 1e-4;
  EXPECT_NEAR(a.sample(t).rate, (a.sample(t + h).value - a.sample(t - h).value) / (2 * h), 1e-6);
  EXPECT_NEAR(a.sample(t).acceleration, (a.sample(t + h).rate - a.sample(t - h).rate) / (2 * h),
              1e-6);
}

TEST(SeaSpectrum, ADeckOnTheSeaCarriesTheWeightAndTheHeavesLoad) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/sea-heave.yaml";
  const ScenarioFile f = load_scenario(file, {"simulation.end_time=20"});
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  const MotionProfile& heave = f.scenario.system->model().base_coordinates()[0].spec.profile;
  constexpr double kMass = 75.0, kG = 9.81;
  double worst = 0.0;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time");
    const double normal = tr.at(i, "heel.normal") + tr.at(i, "toe.normal");
    worst = std::max(worst, std::abs(normal - kMass * (kG + heave.sample(t).acceleration)));
    EXPECT_NEAR(tr.at(i, "heel.shear") + tr.at(i, "toe.shear"), 0.0, 1e-3);
  }
  EXPECT_LT(worst, 1e-4) << "N: the support carries M (g + yb'') and nothing else";
}

TEST(SeaSpectrum, BadSeasAreNamedAndAnOddOneIsWarnedOf) {
  const std::string file = std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/sea-heave.yaml";
  EXPECT_THAT([&] { load_scenario(file, {"base.y.profile.hs=0"}); },
              ThrowsMessage<InputError>(HasSubstr("base.y.profile.hs")));
  EXPECT_THAT([&] { load_scenario(file, {"base.y.profile.tp=-8"}); },
              ThrowsMessage<InputError>(HasSubstr("base.y.profile.tp")));
  const ScenarioFile odd = load_scenario(file, {"base.y.profile.gamma=3.3"});
  ASSERT_EQ(odd.warnings.size(), 1u);
  EXPECT_THAT(odd.warnings[0], HasSubstr("gamma = 1"));
}

}  // namespace
}  // namespace sepdyn
