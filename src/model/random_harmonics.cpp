#include "sepdyn/model/random_harmonics.hpp"

#include <numbers>
#include <random>

namespace sepdyn {

MotionProfile random_phase_harmonics(const std::vector<double>& frequencies,
                                     const std::vector<double>& amplitudes,
                                     std::uint64_t seed,
                                     const std::vector<double>& shifts) {
  std::mt19937_64 random(seed);
  MotionProfile out = MotionProfile::constant(0.0);
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    // the top 53 bits as a double in [0, 1): the same phases everywhere (a distribution's
    // algorithm is the library's own)
    const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
    // a cos(w t + phi) = a sin(w t + phi + pi / 2)
    double phase = 2.0 * std::numbers::pi * u + 0.5 * std::numbers::pi;
    if (!shifts.empty()) phase += shifts[i];
    out.add(MotionProfile::sine(amplitudes[i], frequencies[i], phase));
  }
  return out;
}

}  // namespace sepdyn
