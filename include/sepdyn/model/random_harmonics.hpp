#pragma once
/// \file
/// A random signal as a sum of harmonics with seeded phases: the synthesis behind an irregular
/// sea (sea_spectrum.hpp) and band-limited random forcing (band_noise.hpp). The phases come from
/// a 64-bit Mersenne twister's raw output, so the same seed gives the same signal on every
/// platform and build.

#include <cstdint>
#include <vector>

#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

/// sum_i amplitudes[i] cos(frequencies[i] t + phi_i + shifts[i]) (rad/s), phi_i uniform in
/// [0, 2 pi), drawn in order from `seed` (so a response shifted by a transfer function's phase
/// keeps its excitation's phases); `shifts` may be empty (none).
MotionProfile random_phase_harmonics(const std::vector<double>& frequencies,
                                     const std::vector<double>& amplitudes,
                                     std::uint64_t seed,
                                     const std::vector<double>& shifts = {});

}  // namespace sepdyn
