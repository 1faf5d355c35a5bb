#pragma once
/// \file
/// Band-limited random forcing of a prescribed coordinate (a shaking floor, gusts): seeded white
/// noise filtered to a band, with a flat one-sided density S = rms^2 / (high - low) between the
/// band's ends, synthesised as `components` harmonics at the centres of equal bins, each of
/// amplitude sqrt(2 S df), with random phases (random_harmonics.hpp). The density and the rms
/// may be of the coordinate itself, of its rate or of its acceleration; the profile is the
/// coordinate's (a harmonic of the rate or acceleration divided by w or w^2). It repeats after
/// 1 / df.

#include <cstdint>
#include <string>

#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

struct BandNoise {
  enum class Quantity { Value, Rate, Acceleration };
  double low = 0.1, high = 10.0;  ///< the band, Hz, 0 < low < high
  double rms = 0.0;               ///< of `quantity`, over the band, > 0
  Quantity quantity = Quantity::Value;
  int components = 200;  ///< harmonics, >= 1
  std::uint64_t seed = 1;
};

/// Throws InputError naming `field`.<name> for a value out of range.
void check_band_noise(const BandNoise& noise, const std::string& field);

/// The coordinate's profile.
MotionProfile band_noise(const BandNoise& noise);

}  // namespace sepdyn
