// Band-limited random forcing (model/band_noise.hpp) against its definition: the rms of the
// quantity it is given for, the harmonics only in the band at sqrt(2 S df), the same signal from
// the same seed, derivatives that are the profile's; and in a run (examples/deck/
// shaking-floor.yaml), the supports' shear accelerating the person's centre of mass.

#include "sepdyn/model/band_noise.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// 0.5 to 2.5 Hz in 200 bins of 0.01 Hz: every harmonic is a whole number of cycles in 2 / df =
// 200 s, so samples over that record are orthogonal and the rms is exact
BandNoise noise(BandNoise::Quantity quantity) {
  BandNoise n;
  n.low = 0.5;
  n.high = 2.5;
  n.rms = 0.3;
  n.quantity = quantity;
  n.components = 200;
  n.seed = 11;
  return n;
}
constexpr double kRecord = 200.0;
constexpr int kSamples = 20000;

double rms(const MotionProfile& p, int derivative) {
  double sum = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ProfileSample s = p.sample(kRecord * i / kSamples);
    const double v = derivative == 0 ? s.value : derivative == 1 ? s.rate : s.acceleration;
    sum += v * v;
  }
  return std::sqrt(sum / kSamples);
}

// the record's Fourier amplitude at f (Hz)
double amplitude_at(const MotionProfile& p, double f) {
  double c = 0.0, s = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double t = kRecord * i / kSamples, v = p.sample(t).value;
    c += v * std::cos(2 * std::numbers::pi * f * t);
    s += v * std::sin(2 * std::numbers::pi * f * t);
  }
  return 2.0 * std::hypot(c, s) / kSamples;
}

TEST(BandNoise, ItsRmsIsTheOneGivenForItsQuantity) {
  const BandNoise::Quantity quantities[] = {BandNoise::Quantity::Value, BandNoise::Quantity::Rate,
                                            BandNoise::Quantity::Acceleration};
  for (int k = 0; k < 3; ++k) {
    const MotionProfile p = band_noise(noise(quantities[k]));
    EXPECT_NEAR(rms(p, k), 0.3, 1e-10) << k;
  }
}

TEST(BandNoise, ItsHarmonicsFillTheBandAndNothingElse) {
  const MotionProfile p = band_noise(noise(BandNoise::Quantity::Value));
  // S = rms^2 / (high - low), each bin's harmonic sqrt(2 S df)
  const double each = std::sqrt(2.0 * 0.3 * 0.3 / 2.0 * 0.01);
  for (const double f : {0.505, 1.005, 2.495}) EXPECT_NEAR(amplitude_at(p, f), each, 1e-10) << f;
  for (const double f : {0.3, 0.495, 2.505, 3.0}) EXPECT_NEAR(amplitude_at(p, f), 0.0, 1e-10) << f;
}

TEST(BandNoise, OneSeedOneSignalAndItsDerivativesAreItsOwn) {
  const MotionProfile a = band_noise(noise(BandNoise::Quantity::Acceleration));
  const MotionProfile b = band_noise(noise(BandNoise::Quantity::Acceleration));
  BandNoise other = noise(BandNoise::Quantity::Acceleration);
  other.seed = 12;
  const MotionProfile c = band_noise(other);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double t = 0.037 * i;
    EXPECT_EQ(a.sample(t).value, b.sample(t).value);
    differs = differs || a.sample(t).value != c.sample(t).value;
    const double h = 1e-5;
    EXPECT_NEAR(a.sample(t).rate, (a.sample(t + h).value - a.sample(t - h).value) / (2 * h), 1e-8);
    EXPECT_NEAR(a.sample(t).acceleration, (a.sample(t + h).rate - a.sample(t - h).rate) / (2 * h),
                1e-7);
  }
  EXPECT_TRUE(differs);
}

std::string shaking_floor() {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/shaking-floor.yaml";
}

TEST(BandNoise, BadValuesNameTheField) {
  const std::string profile = "base.x.profile=";
  EXPECT_THAT(
      [&] { load_scenario(shaking_floor(), {profile + "{type: random, band: [2, 1], rms: 1}"}); },
      ThrowsMessage<InputError>(
          HasSubstr("band = 2.000000 to 1.000000: must be 0 < low < high (Hz)")));
  EXPECT_THAT([&] { load_scenario(shaking_floor(), {profile + "{type: random, rms: 0}"}); },
              ThrowsMessage<InputError>(HasSubstr("rms = 0: must be > 0")));
  EXPECT_THAT([&] { load_scenario(shaking_floor(), {profile + "{type: random, rms: 1, psd: 1}"}); },
              ThrowsMessage<InputError>(HasSubstr("psd = given with rms: give the band's rms or")));
  EXPECT_THAT([&] { load_scenario(shaking_floor(), {profile + "{type: random}"}); },
              ThrowsMessage<InputError>(HasSubstr("give the band's rms or")));
  EXPECT_THAT(
      [&] { load_scenario(shaking_floor(), {profile + "{type: random, rms: 1, quantity: jerk}"}); },
      ThrowsMessage<InputError>(HasSubstr("jerk")));
}

// Newton on the whole person: the supports' shear is its mass times its centre of mass's
// acceleration along the floor (second differences of com_x at 0.01 s: (w h)^2 / 12 of it at 2
// Hz, 1.3e-3), and psd gives the rms that sqrt(psd (high - low)) says
TEST(BandNoise, OnTheShakingFloorTheShearAcceleratesThePerson) {
  const ScenarioFile file = load_scenario(shaking_floor());
  // the same noise given by its density, 0.3^2 / 1.5
  const ScenarioFile by_density = load_scenario(
      shaking_floor(), {"base.x.profile={type: random, band: [0.5, 2], psd: 0.06, quantity: "
                        "acceleration, components: 150, seed: 3}"});
  const MotionProfile& given = file.scenario.system->model().base_coordinates()[0].spec.profile;
  const MotionProfile& dense =
      by_density.scenario.system->model().base_coordinates()[0].spec.profile;
  for (double t = 0.0; t < 30.0; t += 0.7)
    EXPECT_NEAR(given.sample(t).acceleration, dense.sample(t).acceleration, 1e-12) << t;
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const Trajectory& tr = r.trajectory;
  const double mass = 75.0, h = 0.01;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 1; i + 1 < tr.num_rows(); ++i) {
    // only between events, on evenly spaced samples with both feet down
    if (std::abs(tr.at(i + 1, 0) - tr.at(i, 0) - h) > 1e-9 ||
        std::abs(tr.at(i, 0) - tr.at(i - 1, 0) - h) > 1e-9)
      continue;
    bool down = true;
    for (std::size_t j = i - 1; j <= i + 1; ++j)
      down = down && tr.at(j, "heel.mode") == 0.0 && tr.at(j, "toe.mode") != 2.0;
    if (!down) continue;
    const double a =
        (tr.at(i + 1, "com_x") - 2 * tr.at(i, "com_x") + tr.at(i - 1, "com_x")) / (h * h);
    const double shear = tr.at(i, "heel.shear") + tr.at(i, "toe.shear");
    worst = std::max(worst, std::abs(shear - mass * a));
    scale = std::max(scale, std::abs(shear));
  }
  ASSERT_GT(scale, 10.0);
  EXPECT_LT(worst, 3e-3 * scale);
}

}  // namespace
}  // namespace sepdyn
