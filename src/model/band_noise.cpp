#include "sepdyn/model/band_noise.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "sepdyn/common/error.hpp"
#include "sepdyn/model/random_harmonics.hpp"

namespace sepdyn {

void check_band_noise(const BandNoise& noise, const std::string& field) {
  check_input(std::isfinite(noise.low) && noise.low > 0.0 && std::isfinite(noise.high) &&
                  noise.high > noise.low,
              field + ".band", std::to_string(noise.low) + " to " + std::to_string(noise.high),
              "must be 0 < low < high (Hz)");
  check_input(std::isfinite(noise.rms) && noise.rms > 0.0, field + ".rms", noise.rms,
              "must be > 0 (the quantity's root mean square over the band)");
  check_input(noise.components >= 1 && noise.components <= 100000, field + ".components",
              noise.components, "must be in [1, 100000]");
}

MotionProfile band_noise(const BandNoise& noise) {
  const double df = (noise.high - noise.low) / noise.components;
  const double density = noise.rms * noise.rms / (noise.high - noise.low);
  const double amplitude = std::sqrt(2.0 * density * df);
  const int order = noise.quantity == BandNoise::Quantity::Value  ? 0
                    : noise.quantity == BandNoise::Quantity::Rate ? 1
                                                                  : 2;
  std::vector<double> frequencies, amplitudes;
  for (int i = 0; i < noise.components; ++i) {
    const double w = 2.0 * std::numbers::pi * (noise.low + (i + 0.5) * df);
    frequencies.push_back(w);
    // a harmonic of the rate (or acceleration) is w (or w^2) times the coordinate's
    amplitudes.push_back(amplitude / std::pow(w, order));
  }
  return random_phase_harmonics(frequencies, amplitudes, noise.seed);
}

}  // namespace sepdyn
