#pragma once
/// \file
/// Irregular seas: the JONSWAP and Pierson-Moskowitz wave spectra, and a seeded sea surface
/// synthesised from one of them as a sum of random-phase harmonics (docs/deck.md).
///
/// JONSWAP, as in DNV-RP-C205 (for the peak frequency w_p = 2 pi / T_p):
///   S(w) = A_g S_PM(w) gamma^exp(-(w - w_p)^2 / (2 sigma^2 w_p^2)),
///   S_PM(w) = (5/16) H_s^2 w_p^4 w^-5 exp(-5/4 (w_p / w)^4),  A_g = 1 - 0.287 ln(gamma),
/// sigma = 0.07 for w <= w_p and 0.09 above. gamma = 1 is Pierson-Moskowitz. Its area, the
/// variance m0, is H_s^2 / 16 to within a few per cent (A_g's approximation).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

struct SeaState {
  double significant_height = 1.0;  ///< H_s, m, > 0
  double peak_period = 8.0;         ///< T_p, s, > 0
  double gamma = 3.3;               ///< the peak enhancement, in [1, 7] (1: Pierson-Moskowitz)
  int components = 200;             ///< harmonics, >= 1
  double low = 0.5, high = 5.0;     ///< the band, as multiples of w_p
  std::uint64_t seed = 1;
};

/// S(w), m^2 s / rad (one-sided).
double jonswap_density(const SeaState& sea, double angular_frequency);

/// JONSWAP's usual range of validity, 3.6 sqrt(H_s) < T_p < 5 sqrt(H_s) (T_p in s, H_s in m);
/// Pierson-Moskowitz (gamma = 1) is taken anywhere.
bool jonswap_valid(const SeaState& sea);

/// DNV-RP-C205's gamma for the sea's T_p / sqrt(H_s) = r: 5 for r <= 3.6, exp(5.75 - 1.15 r)
/// between, 1 (Pierson-Moskowitz) for r >= 5.
double suggested_gamma(const SeaState& sea);

/// Throws InputError naming `field`.<name> for a value out of range.
void check_sea_state(const SeaState& sea, const std::string& field);

/// The surface elevation as a profile: sum_i a_i cos(w_i t + phi_i) over `components` equal
/// bins of [low, high] w_p, w_i at each bin's centre, a_i = sqrt(2 S(w_i) dw), phi_i uniform in
/// [0, 2 pi) from a 64-bit Mersenne twister seeded with `seed` (the same on every platform).
/// It repeats after 2 pi / dw.
MotionProfile sea_elevation(const SeaState& sea);

/// A response amplitude operator: a vessel's response per metre of wave amplitude at a deck
/// point (m/m for heave, rad/m for roll or pitch) and its phase lead over the wave (rad),
/// against the wave's angular frequency (rad/s, increasing). Between the table's frequencies
/// gain and phase are linear; outside it they hold their end values.
struct ResponseTable {
  std::vector<double> frequency, gain, phase;
  /// Throws InputError naming `field`.<name>: sizes, increasing frequencies, finite values.
  void check(const std::string& field) const;
  /// gain and phase at w
  std::pair<double, double> at(double w) const;
};

/// The response to the sea through `rao`: sum_i a_i G(w_i) cos(w_i t + phi_i + P(w_i)), with the
/// sea's own harmonics and phases (sea_elevation), so that responses of one sea from one seed
/// (heave, roll, pitch) move together.
MotionProfile sea_response(const SeaState& sea, const ResponseTable& rao);

/// The response to one regular wave A cos(w t + phase): A G(w) cos(w t + phase + P(w)).
MotionProfile wave_response(double amplitude,
                            double frequency,
                            double phase,
                            const ResponseTable& rao);

/// The surface's slope d eta / dx (rad, small) at the point of sea_elevation, with the sea's own
/// harmonics and phases, for deep-water waves travelling in +x (wave number k = w^2 / g):
/// eta(x, t) = sum_i a_i cos(w_i t - k_i x + phi_i), so d eta / dx = sum_i a_i k_i sin(w_i t +
/// phi_i) at x = 0.
MotionProfile sea_slope(const SeaState& sea, double gravity);

/// The slope under one regular wave A cos(w t + phase): A (w^2 / g) sin(w t + phase).
MotionProfile wave_slope(double amplitude, double frequency, double phase, double gravity);

/// The sea as a thin rectangular plate of length L centred on the point feels it (the
/// Froude-Krylov loads): `elevation` is the heave force over rho g L B, the surface averaged
/// along the plate, each harmonic of sea_elevation times sin(u) / u with u = k L / 2; `slope` is
/// the pitch moment over rho g B L^3 / 12, each harmonic of sea_slope times
/// 3 (sin u - u cos u) / u^3. Both are the point's as L -> 0; a wave as long as the plate
/// (u = pi) lifts it not at all.
struct SeaUnderPlate {
  MotionProfile elevation, slope;
};
SeaUnderPlate sea_under_plate(const SeaState& sea, double length, double gravity);

/// The same under one regular wave A cos(w t + phase).
SeaUnderPlate wave_under_plate(
    double amplitude, double frequency, double phase, double length, double gravity);

}  // namespace sepdyn
