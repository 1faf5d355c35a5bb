#include "sepdyn/model/sea_spectrum.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "sepdyn/common/error.hpp"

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

MotionProfile sea_elevation(const SeaState& sea) {
  const double wp = 2.0 * std::numbers::pi / sea.peak_period;
  const double w0 = sea.low * wp, dw = (sea.high - sea.low) * wp / sea.components;
  std::mt19937_64 random(sea.seed);
  MotionProfile out = MotionProfile::constant(0.0);
  for (int i = 0; i < sea.components; ++i) {
    const double w = w0 + (i + 0.5) * dw;
    const double amplitude = std::sqrt(2.0 * jonswap_density(sea, w) * dw);
    // the top 53 bits as a double in [0, 1): the same phases everywhere (a distribution's
    // algorithm is the library's own)
    const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
    // a cos(w t + phi) = a sin(w t + phi + pi / 2)
    out.add(MotionProfile::sine(amplitude, w, 2.0 * std::numbers::pi * u + 0.5 * std::numbers::pi));
  }
  return out;
}

}  // namespace sepdyn
