#include "sepdyn/model/sea_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sepdyn/common/error.hpp"
#include "sepdyn/model/random_harmonics.hpp"

namespace sepdyn {

double jonswap_density(const SeaState& sea, double w) {
  if (!(w > 0.0)) return 0.0;
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  const double hs = sea.significant_height;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) *
                    std::exp(-1.25 * std::pow(wp / w, 4));
  const double sigma = w <= wp ? 0.07 : 0.09;
  const double normalisation = 1.0 - 0.287 * std::log(sea.gamma);
  const double d = (w - wp) / (sigma * wp);
  return normalisation * pm * std::pow(sea.gamma, std::exp(-0.5 * d * d));
}

bool jonswap_valid(const SeaState& sea) {
  const double r = sea.peak_period / std::sqrt(sea.significant_height);
  return sea.gamma == 1.0 || (r > 3.6 && r < 5.0);
}

double suggested_gamma(const SeaState& sea) {
  const double r = sea.peak_period / std::sqrt(sea.significant_height);
  return r <= 3.6 ? 5.0 : r >= 5.0 ? 1.0 : std::exp(5.75 - 1.15 * r);
}

void check_sea_state(const SeaState& sea, const std::string& field) {
  check_input(std::isfinite(sea.significant_height) && sea.significant_height > 0.0, field + ".hs",
              sea.significant_height, "must be > 0 (m): the significant height");
  check_input(std::isfinite(sea.peak_period) && sea.peak_period > 0.0, field + ".tp",
              sea.peak_period, "must be > 0 (s): the peak period");
  check_input(std::isfinite(sea.gamma) && sea.gamma >= 1.0 && sea.gamma <= 7.0, field + ".gamma",
              sea.gamma, "must be in [1, 7] (1: Pierson-Moskowitz; 3.3 typical)");
  check_input(sea.components >= 1 && sea.components <= 100000, field + ".components",
              sea.components, "must be in [1, 100000]");
  check_input(
      std::isfinite(sea.low) && sea.low > 0.0 && std::isfinite(sea.high) && sea.high > sea.low,
      field + ".band", std::to_string(sea.low) + " to " + std::to_string(sea.high),
      "must be 0 < low < high (multiples of the peak frequency)");
}

namespace {

// the sea's harmonics: bin centres and amplitudes sqrt(2 S dw)
void sea_harmonics(const SeaState& sea,
                   std::vector<double>& frequencies,
                   std::vector<double>& amplitudes) {
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  const double w0 = sea.low * wp, dw = (sea.high - sea.low) * wp / sea.components;
  for (int i = 0; i < sea.components; ++i) {
    const double w = w0 + (i + 0.5) * dw;
    frequencies.push_back(w);
    amplitudes.push_back(std::sqrt(2.0 * jonswap_density(sea, w) * dw));
  }
}

}  // namespace

MotionProfile sea_elevation(const SeaState& sea) {
  std::vector<double> frequencies, amplitudes;
  sea_harmonics(sea, frequencies, amplitudes);
  return random_phase_harmonics(frequencies, amplitudes, sea.seed);
}

void ResponseTable::check(const std::string& field) const {
  check_input(!frequency.empty(), field + ".frequency", "[]", "give at least one frequency");
  check_input(gain.size() == frequency.size(), field + ".gain",
              std::to_string(gain.size()) + " values",
              "one per frequency (" + std::to_string(frequency.size()) + ")");
  check_input(phase.size() == frequency.size(), field + ".phase",
              std::to_string(phase.size()) + " values",
              "one per frequency (" + std::to_string(frequency.size()) + ")");
  for (std::size_t i = 0; i < frequency.size(); ++i) {
    std::string at = "[";  // (appended: GCC 12 warns falsely on "[" + to_string(i))
    at.append(std::to_string(i)).append("]");
    check_input(std::isfinite(frequency[i]) && frequency[i] >= 0.0, field + ".frequency" + at,
                frequency[i], "must be finite and >= 0 (rad/s)");
    check_input(i == 0 || frequency[i] > frequency[i - 1], field + ".frequency" + at, frequency[i],
                "must increase (an RAO table is monotonic in frequency)");
    check_input(std::isfinite(gain[i]) && gain[i] >= 0.0, field + ".gain" + at, gain[i],
                "must be finite and >= 0");
    check_input(std::isfinite(phase[i]), field + ".phase" + at, phase[i], "must be finite (rad)");
  }
}

std::pair<double, double> ResponseTable::at(double w) const {
  if (w <= frequency.front()) return {gain.front(), phase.front()};
  if (w >= frequency.back()) return {gain.back(), phase.back()};
  const auto hi = static_cast<std::size_t>(std::upper_bound(frequency.begin(), frequency.end(), w) -
                                           frequency.begin());
  const std::size_t lo = hi - 1;
  const double u = (w - frequency[lo]) / (frequency[hi] - frequency[lo]);
  return {gain[lo] + u * (gain[hi] - gain[lo]), phase[lo] + u * (phase[hi] - phase[lo])};
}

MotionProfile sea_response(const SeaState& sea, const ResponseTable& rao) {
  std::vector<double> frequencies, amplitudes, shifts;
  sea_harmonics(sea, frequencies, amplitudes);
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const auto [gain, phase] = rao.at(frequencies[i]);
    amplitudes[i] *= gain;
    shifts.push_back(phase);
  }
  return random_phase_harmonics(frequencies, amplitudes, sea.seed, shifts);
}

MotionProfile wave_response(double amplitude,
                            double frequency,
                            double phase,
                            const ResponseTable& rao) {
  const auto [gain, lead] = rao.at(frequency);
  // A cos(x) = A sin(x + pi / 2)
  return MotionProfile::sine(amplitude * gain, frequency, phase + lead + 0.5 * std::numbers::pi);
}

MotionProfile sea_slope(const SeaState& sea, double gravity) {
  std::vector<double> frequencies, amplitudes;
  sea_harmonics(sea, frequencies, amplitudes);
  // eta(x, t) = a cos(w t - k x + phi): d eta / dx at x = 0 is a k cos(w t + phi - pi / 2)
  for (std::size_t i = 0; i < frequencies.size(); ++i)
    amplitudes[i] *= frequencies[i] * frequencies[i] / gravity;
  const std::vector<double> shifts(frequencies.size(), -0.5 * std::numbers::pi);
  return random_phase_harmonics(frequencies, amplitudes, sea.seed, shifts);
}

MotionProfile wave_slope(double amplitude, double frequency, double phase, double gravity) {
  // A k cos(w t + phase - pi / 2) = A k sin(w t + phase)
  return MotionProfile::sine(amplitude * frequency * frequency / gravity, frequency, phase);
}

namespace {

// a harmonic's heave and pitch factors over a plate of length L, u = k L / 2 (series below 1e-3,
// where the closed forms cancel)
double heave_factor(double u) {
  return u < 1e-3 ? 1.0 - u * u / 6.0 : std::sin(u) / u;
}
double pitch_factor(double u) {
  return u < 1e-3 ? 1.0 - u * u / 10.0 : 3.0 * (std::sin(u) - u * std::cos(u)) / (u * u * u);
}

}  // namespace

SeaUnderPlate sea_under_plate(const SeaState& sea, double length, double gravity) {
  std::vector<double> frequencies, amplitudes;
  sea_harmonics(sea, frequencies, amplitudes);
  std::vector<double> heave = amplitudes, pitch = amplitudes;
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const double k = frequencies[i] * frequencies[i] / gravity, u = 0.5 * k * length;
    heave[i] *= heave_factor(u);
    pitch[i] *= k * pitch_factor(u);
  }
  const std::vector<double> shifts(frequencies.size(), -0.5 * std::numbers::pi);
  return {random_phase_harmonics(frequencies, heave, sea.seed),
          random_phase_harmonics(frequencies, pitch, sea.seed, shifts)};
}

SeaUnderPlate wave_under_plate(
    double amplitude, double frequency, double phase, double length, double gravity) {
  const double k = frequency * frequency / gravity, u = 0.5 * k * length;
  return {
      MotionProfile::sine(amplitude * heave_factor(u), frequency, phase + 0.5 * std::numbers::pi),
      MotionProfile::sine(amplitude * k * pitch_factor(u), frequency, phase)};
}

}  // namespace sepdyn
