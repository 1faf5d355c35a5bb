#pragma once
/// \file
/// Seeded noise on a sensory channel: a table of samples on a fixed grid over the run,
/// linearly interpolated, so that a run's noise is a function of time alone (the same for any
/// integrator, step or output interval) and the same seed gives the same run.
///
/// White noise has the one-sided power spectral density `psd` (units^2/Hz) up to the grid's
/// Nyquist frequency 1 / (2 step): variance psd / (2 step). Filtered noise is that white noise
/// through a first-order low-pass at `corner` Hz, psd / (1 + (f / corner)^2), variance
/// psd pi corner / 2, by the filter's exact discretisation. Both start at zero at the run's start
/// (so an equilibrium there is the noiseless one) and hold their last value past the table.

#include <cstdint>
#include <string>
#include <vector>

namespace sepdyn {

struct NoiseSpec {
  double psd = 0.0;     ///< one-sided, units^2/Hz (> 0 when used)
  double corner = 0.0;  ///< Hz; 0: white
  double step = 1e-3;   ///< the grid, s
  std::uint64_t seed = 1;
};

class SensorNoise {
 public:
  SensorNoise() = default;  ///< none: zero everywhere
  /// Over [start, end]; throws InputError naming `field` for a psd <= 0, a negative corner or a
  /// step <= 0, or a table of more than 1e8 samples.
  SensorNoise(const NoiseSpec& spec, double start, double end, const std::string& field);
  double at(double t) const;
  /// The stationary variance the spec describes.
  static double variance(const NoiseSpec& spec);

 private:
  double start_ = 0.0, step_ = 1.0;
  std::vector<double> samples_;
};

}  // namespace sepdyn
