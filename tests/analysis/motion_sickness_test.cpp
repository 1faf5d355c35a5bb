// Motion sickness against closed forms: the W_f filter in the time domain against its exact
// frequency response, and the MSDV and O'Hanlon-McCauley incidence of a deck heaving as a pure
// sinusoid against theirs, in analysis and in a run's summary.

#include "sepdyn/analysis/motion_sickness.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"

namespace sepdyn {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the steady amplitude of a filtered sinusoid (its last 20 periods), over the input's
double time_domain_gain(double f, double h) {
  const double period = 1.0 / f, duration = 200.0 * period;
  std::vector<double> a;
  for (double t = 0.0; t < duration; t += h) a.push_back(std::sin(2 * kPi * f * t));
  const std::vector<double> aw = weight_motion_sickness(a, h);
  double peak = 0.0;
  for (std::size_t i = a.size() - static_cast<std::size_t>(20 * period / h); i < a.size(); ++i)
    peak = std::max(peak, std::abs(aw[i]));
  return peak;
}

TEST(MotionSickness, TheFilterHasTheWeightingsFrequencyResponse) {
  for (const double f : {0.05, 0.1, 0.16, 0.25, 0.4, 0.63, 1.0}) {
    const double exact = std::abs(motion_sickness_weighting(f));
    // sampled at 100 Hz, as an output interval of 0.01 s; the peak of the samples is within
    // (pi f h)^2 / 2 of the amplitude
    EXPECT_NEAR(time_domain_gain(f, 0.01), exact, 2e-3 * exact) << f;
  }
  // the shape W_f is meant to have: a plateau near 1 from 0.125 to 0.25 Hz, falling steeply on
  // both sides (motion sickness is a low-frequency effect)
  for (const double f : {0.125, 0.16, 0.2, 0.25})
    EXPECT_NEAR(std::abs(motion_sickness_weighting(f)), 0.93, 0.09) << f;
  EXPECT_LT(std::abs(motion_sickness_weighting(0.02)), 0.03);
  EXPECT_LT(std::abs(motion_sickness_weighting(2.0)), 0.002);
}

// a sinusoid of amplitude A at f over T: a_w has amplitude |W_f(f)| A, so MSDV = |W_f(f)| A
// sqrt(T / 2) once the filter's start has died away; the mean absolute value is 2 A / pi
TEST(MotionSickness, APureSinusoidsDoseAndIncidenceAreTheirClosedForms) {
  const double f = 0.2, amplitude = 1.5, duration = 1800.0, h = 0.05, g = 9.81;
  std::vector<double> time, a;
  for (int i = 0; i * h <= duration + 1e-9; ++i) {
    time.push_back(i * h);
    a.push_back(amplitude * std::sin(2 * kPi * f * i * h));
  }
  const MotionSickness m = motion_sickness(time, a, g);
  const double gain = std::abs(motion_sickness_weighting(f));
  EXPECT_NEAR(m.exposure, duration, 1e-9);
  EXPECT_NEAR(m.msdv, gain * amplitude * std::sqrt(duration / 2), 5e-3 * m.msdv);
  EXPECT_NEAR(m.weighted_rms, gain * amplitude / std::sqrt(2.0), 5e-3 * m.weighted_rms);
  EXPECT_NEAR(m.vomiting_incidence, m.msdv / 3, 1e-12);
  EXPECT_NEAR(m.mean_abs_acceleration, 2 * amplitude / kPi, 1e-3);
  EXPECT_NEAR(m.mean_frequency, 2 * kPi * f, 1e-6 * 2 * kPi * f);
  // O'Hanlon and McCauley by hand: log10(0.0973) = -1.0117, mu = -0.819 + 2.32 (0.0992)^2 =
  // -0.7962, z = -0.5388, Phi(z) = 0.2950
  EXPECT_NEAR(ohanlon_mccauley_incidence(2 * amplitude / kPi, 2 * kPi * f, g), 29.50, 0.05);
  EXPECT_NEAR(m.incidence_2h, ohanlon_mccauley_incidence(2 * amplitude / kPi, 2 * kPi * f, g),
              0.05);
  // the dose as it builds: the closed form's sqrt(t) growth once the filter has settled (after
  // 200 s, to 1 %), ending at the whole record's dose
  ASSERT_LE(m.dose.size(), 501u);
  ASSERT_EQ(m.dose.size(), m.dose_time.size());
  EXPECT_EQ(m.dose.back(), m.msdv);
  EXPECT_NEAR(m.dose_time.back(), duration, 1e-6);  // the resampled step h, summed
  for (std::size_t k = 0; k < m.dose.size(); ++k) {
    if (k > 0) {
      EXPECT_GE(m.dose[k], m.dose[k - 1]);
    }
    if (m.dose_time[k] >= 200.0) {
      EXPECT_NEAR(m.dose[k], gain * amplitude * std::sqrt(m.dose_time[k] / 2), 1e-2 * m.dose[k])
          << m.dose_time[k];
    }
  }
}

TEST(MotionSickness, TheSummaryOfAHeavingDeckGivesTheSinusoidsDose) {
  // the person of examples/deck/sea-heave.yaml on a deck heaving 0.5 m at 0.2 Hz for 10 min
  const double f = 0.2, height = 0.5, w = 2 * kPi * f;
  std::ostringstream profile;
  profile.precision(17);
  profile << "base.y.profile={type: sine, amplitude: " << height << ", angular_frequency: " << w
          << "}";
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/deck/sea-heave.yaml",
                    {profile.str(), "simulation.end_time=600"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const nlohmann::json s = make_summary(file, r)["motion_sickness"];
  const double amplitude = height * w * w;  // of the acceleration
  const double gain = std::abs(motion_sickness_weighting(f));
  EXPECT_EQ(s["coordinate"], "yb");
  EXPECT_NEAR(s["msdv_m_s1_5"].get<double>(), gain * amplitude * std::sqrt(600.0 / 2),
              1e-2 * s["msdv_m_s1_5"].get<double>());
  EXPECT_NEAR(s["mean_abs_acceleration_m_s2"].get<double>(), 2 * amplitude / kPi, 2e-3);
  EXPECT_NEAR(s["mean_frequency_rad_s"].get<double>(), w, 1e-6 * w);
}

}  // namespace
}  // namespace sepdyn
