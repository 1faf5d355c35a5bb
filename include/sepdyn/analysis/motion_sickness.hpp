#pragma once
/// \file
/// Motion sickness from a vertical acceleration record (docs/deck.md):
/// - ISO 2631-1's motion sickness dose value, MSDV_z = sqrt(integral a_w^2 dt), where a_w is the
///   acceleration weighted by W_f: band limits at 0.08 and 0.63 Hz (second-order Butterworth), an
///   acceleration-velocity transition at 0.25 Hz (Q 0.86) and an upward step from 0.0625 Hz
///   (Q 0.80) to 0.1 Hz (Q 0.80); its Annex D estimate of the share of unadapted adults who may
///   vomit, K_m MSDV_z with K_m = 1/3;
/// - O'Hanlon and McCauley's incidence over 2 hours of a vertical sinusoid of frequency w
///   (rad/s) and mean absolute acceleration a: MSI = 100 Phi((log10(a / g) - mu) / 0.4),
///   mu = -0.819 + 2.32 (log10 w)^2.

#include <complex>
#include <vector>

namespace sepdyn {

/// W_f's frequency response at f (Hz): the product of the four factors above, evaluated exactly.
std::complex<double> motion_sickness_weighting(double frequency);

/// The acceleration weighted by W_f, sampled every `step` seconds from `acceleration` (uniform
/// samples, the filter at rest before the first): the four factors as second-order sections,
/// each discretised by the bilinear transform prewarped at its own corner frequency.
std::vector<double> weight_motion_sickness(const std::vector<double>& acceleration, double step);

/// What a record of the vertical acceleration gives.
struct MotionSickness {
  double exposure = 0.0;               ///< s, the record's length
  double weighted_rms = 0.0;           ///< m/s^2, of a_w
  double msdv = 0.0;                   ///< m/s^1.5
  double vomiting_incidence = 0.0;     ///< %, K_m MSDV_z (ISO 2631-1 Annex D)
  double mean_abs_acceleration = 0.0;  ///< m/s^2, of the unweighted record
  double mean_frequency = 0.0;  ///< rad/s: 2 pi over the mean period between zero up-crossings
  double incidence_2h = 0.0;    ///< %, O'Hanlon and McCauley at those two
  /// The dose as it builds, sqrt(integral from the start to t of a_w^2 dt), at `dose_time` (s):
  /// at most about 500 evenly spaced times of the record, its end last (where it is `msdv`).
  std::vector<double> dose_time, dose;
};

/// The record `acceleration` at `time` (s, increasing; resampled linearly onto its smallest
/// step when the steps differ). `gravity` scales O'Hanlon and McCauley's acceleration.
MotionSickness motion_sickness(const std::vector<double>& time,
                               const std::vector<double>& acceleration,
                               double gravity);

/// O'Hanlon and McCauley's 2-hour incidence (%) at mean absolute acceleration a (m/s^2) and
/// frequency w (rad/s).
double ohanlon_mccauley_incidence(double mean_abs_acceleration, double frequency, double gravity);

}  // namespace sepdyn
