// Sensory feedback (control/sensory.hpp): against the delayed PD it reduces to, against the
// static lean each channel predicts on a tilted platform, and the noise's reproducibility and
// variance.

#include <cmath>
#include <complex>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/analysis/delay_stability.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/control/sensory.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kMgh = 75.0 * 9.81 * 0.83, kKp = 943.9, kPassive = 60.0, kTilt = 0.035;
const std::string kSenses = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/senses.yaml";
const std::string kDelayed =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/delayed-pendulum.yaml";

// the three weights, the noise off
std::vector<std::string> weights(double vestibular, double proprioceptive, double visual) {
  return {"controller.channels.vestibular.weight=" + std::to_string(vestibular),
          "controller.channels.proprioceptive.weight=" + std::to_string(proprioceptive),
          "controller.channels.visual.weight=" + std::to_string(visual),
          "controller.channels.vestibular.noise.psd=1e-300"};
}

// one channel, on a fixed base, no passive term: the delayed PD of delayed-pendulum.yaml. The
// two runs step differently (BDF lands on the senses' still tilt ramp's breakpoints), so they
// agree to their integration error: at rtol 1e-10, far below the 1e-9 rad asked.
TEST(SensoryFeedback, OneChannelOnAFixedBaseIsTheDelayedPd) {
  const std::vector<std::string> tight = {"simulation.rtol=1e-10", "simulation.atol=1e-12"};
  std::vector<std::string> pd_sets = tight;
  pd_sets.push_back("simulation.end_time=5");
  const SimulationResult pd = run(load_scenario(kDelayed, pd_sets).scenario);
  for (const char* channel : {"vestibular", "proprioceptive", "visual"}) {
    std::vector<std::string> sets = {"base.tilt.profile.to=0",
                                     "controller.passive.stiffness=0",
                                     "controller.passive.damping=0",
                                     "initial.q.th=0.02",
                                     "simulation.end_time=5",
                                     "controller.channels.vestibular.noise.psd=1e-300",
                                     tight[0],
                                     tight[1]};
    for (const char* c : {"vestibular", "proprioceptive", "visual"}) {
      sets.push_back(std::string("controller.channels.") + c +
                     ".weight=" + (std::string(c) == channel ? "1" : "0"));
      sets.push_back(std::string("controller.channels.") + c + ".delay=0.2");
    }
    const SimulationResult s = run(load_scenario(kSenses, sets).scenario);
    ASSERT_TRUE(s.completed) << s.error;
    ASSERT_EQ(s.trajectory.num_rows(), pd.trajectory.num_rows());
    for (std::size_t i = 0; i < pd.trajectory.num_rows(); ++i) {
      EXPECT_NEAR(s.trajectory.at(i, "th"), pd.trajectory.at(i, "th"), 1e-9) << channel << " " << i;
    }
  }
}

// the world angle phi the body settles at on the tilted platform: m g h sin(phi) = KP e + k th,
// e the channels' weighted tilt error, th = phi - beta the angle to the platform
double static_lean(double vestibular, double proprioceptive, double visual) {
  double phi = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double f = kMgh * std::sin(phi) -
                     kKp * (vestibular * phi + proprioceptive * (phi - kTilt) + visual * phi) -
                     kPassive * (phi - kTilt);
    const double df =
        kMgh * std::cos(phi) - kKp * (vestibular + proprioceptive + visual) - kPassive;
    phi -= f / df;
  }
  return phi;
}

TEST(SensoryFeedback, EachChannelSettlesAtItsStaticLean) {
  const struct {
    double w[3];
  } cases[] = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{0.1, 0.7, 0.2}}};
  for (const auto& c : cases) {
    const SimulationResult r =
        run(load_scenario(kSenses, weights(c.w[0], c.w[1], c.w[2])).scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const std::size_t last = r.trajectory.num_rows() - 1;
    const double phi = r.trajectory.at(last, "th") + kTilt;
    EXPECT_NEAR(phi, static_lean(c.w[0], c.w[1], c.w[2]), 1e-6)
        << c.w[0] << " " << c.w[1] << " " << c.w[2];
  }
  // the example's own figure (its comment)
  EXPECT_NEAR(static_lean(0.1, 0.7, 0.2), 0.06408, 1e-5);
}

// a visual scene that turns with the platform reads like the platform: proprioception
TEST(SensoryFeedback, AVisualSceneMovingWithThePlatformIsLikeProprioception) {
  std::vector<std::string> sets = weights(0, 0, 1);
  for (const char* s : {"type=smooth_ramp", "from=0", "to=0.035", "start=1", "duration=1"})
    sets.push_back(std::string("controller.channels.visual.scene.") + s);
  const SimulationResult r = run(load_scenario(kSenses, sets).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_NEAR(r.trajectory.at(r.trajectory.num_rows() - 1, "th") + kTilt, static_lean(0, 1, 0),
              1e-6);
}

// weights summing to 1 at one delay, with the passive stiffness k and damping b: the
// characteristic function J s^2 + b s + k - m g h + (KP + KD s) e^{-s tau}; at s = i w
//   J^2 w^4 + (b^2 - KD^2 - 2 J (k - m g h)) w^2 + (k - m g h)^2 - KP^2 = 0
// and w tau = arg(KP + i KD w) - arg(J w^2 + m g h - k - i b w)
TEST(SensoryFeedback, TheDelayMarginOfTheWeightedChannelsIsTheClosedForms) {
  const double J = 66.0, kd = 313.5, k = kPassive, b = 20.0;
  const double A = J * J, B = b * b - kd * kd - 2 * J * (k - kMgh),
               C = (k - kMgh) * (k - kMgh) - kKp * kKp;
  const double w = std::sqrt((-B + std::sqrt(B * B - 4 * A * C)) / (2 * A));
  double phase = std::arg(std::complex<double>(kKp, kd * w)) -
                 std::arg(std::complex<double>(J * w * w + kMgh - k, -b * w));
  if (phase < 0) phase += 2 * std::numbers::pi;
  const Scenario s = load_scenario(kSenses, {}).scenario;
  const Linearization lin = linearize(s, find_equilibrium(s, 0.0), 0.0);
  ASSERT_EQ(lin.delays, std::vector<double>{0.15});
  const DelayMargin m = delay_margin(lin.delayed(), 5.0);
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.delay, phase / w, 1e-6);
  EXPECT_NEAR(m.frequency, w, 1e-5);
}

TEST(SensoryFeedback, NoiseIsSeededAndReproducible) {
  auto sway = [](const char* seed) {
    const SimulationResult r = run(
        load_scenario(kSenses, {"simulation.end_time=5",
                                std::string("controller.channels.vestibular.noise.seed=") + seed})
            .scenario);
    EXPECT_TRUE(r.completed) << r.error;
    return r.trajectory.at(r.trajectory.num_rows() - 1, "th");
  };
  EXPECT_EQ(sway("7"), sway("7"));
  EXPECT_NE(sway("7"), sway("8"));
}

TEST(SensorNoise, HasTheVarianceItsSpectrumGives) {
  for (double corner : {0.0, 2.0}) {
    const NoiseSpec spec{1e-4, corner, 1e-3, 42};
    const SensorNoise noise(spec, 0.0, 2000.0, "noise");
    double sum = 0.0, sum2 = 0.0;
    const int n = 2000000;
    for (int i = 1000; i < n; ++i) {  // past the start's zero and the filter's settling
      const double v = noise.at(i * 1e-3);
      sum += v;
      sum2 += v * v;
    }
    const double count = n - 1000, mean = sum / count, var = sum2 / count - mean * mean;
    EXPECT_NEAR(var / SensorNoise::variance(spec), 1.0, 0.03) << corner;
    EXPECT_NEAR(noise.at(0.0), 0.0, 0.0);
  }
}

TEST(SensoryFeedback, DeficitsSetTheirDocumentedParameters) {
  SensorySpec base;
  base.channels = {ChannelSpec{0.1, 0.15, {}}, ChannelSpec{0.7, 0.15, {}},
                   ChannelSpec{0.2, 0.15, {}}};
  SensorySpec s = base;
  apply_deficit("vestibular-loss", s, "d");
  EXPECT_EQ(s.channels[0].weight, 0.0);
  s = base;
  apply_deficit("eyes-closed", s, "d");
  EXPECT_EQ(s.channels[2].weight, 0.0);
  s = base;
  apply_deficit("neuropathy", s, "d");
  EXPECT_DOUBLE_EQ(s.channels[1].weight, 0.35);
  EXPECT_DOUBLE_EQ(s.channels[1].delay, 0.19);
  s = base;
  apply_deficit("slowed-reflexes", s, "d");
  for (const ChannelSpec& c : s.channels) EXPECT_DOUBLE_EQ(c.delay, 0.2);
  EXPECT_THAT([&] { apply_deficit("blind", s, "controller.deficit"); },
              ThrowsMessage<InputError>(HasSubstr("controller.deficit")));
  // every deficit runs
  for (const char* d : {"vestibular-loss", "eyes-closed", "neuropathy", "slowed-reflexes"}) {
    const SimulationResult r = run(
        load_scenario(kSenses, {std::string("controller.deficit=") + d, "simulation.end_time=3"})
            .scenario);
    EXPECT_TRUE(r.completed) << d << ": " << r.error;
  }
}

TEST(SensoryFeedback, RefusesBadInput) {
  EXPECT_THAT([] { load_scenario(kSenses, {"controller.channels.vestibular.noise.psd=-1"}); },
              ThrowsMessage<InputError>(HasSubstr("psd")));
  EXPECT_THAT([] { load_scenario(kSenses, {"controller.channels.visual.delay=-0.1"}); },
              ThrowsMessage<InputError>(HasSubstr("delay")));
  EXPECT_THAT([] { load_scenario(kSenses, {"controller.channels.smell={weight: 1}"}); },
              ThrowsMessage<InputError>(HasSubstr("smell")));
  EXPECT_THAT([] { load_scenario(kSenses, {"controller.body=nose"}); },
              ThrowsMessage<InputError>(HasSubstr("nose")));
  EXPECT_THAT([] { load_scenario(kSenses, {"controller.channels.proprioceptive.delay=40"}); },
              ThrowsMessage<InputError>(HasSubstr("shorter than the run")));
}

}  // namespace
}  // namespace sepdyn
