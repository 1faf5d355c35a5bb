#include "sepdyn/control/sensor_noise.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

double SensorNoise::variance(const NoiseSpec& spec) {
  if (spec.corner > 0.0) return spec.psd * std::numbers::pi * spec.corner / 2.0;
  return spec.psd / (2.0 * spec.step);
}

SensorNoise::SensorNoise(const NoiseSpec& spec, double start, double end, const std::string& field)
    : start_(start), step_(spec.step) {
  check_input(std::isfinite(spec.psd) && spec.psd > 0.0, field + ".psd", spec.psd,
              "must be finite and > 0 (units^2/Hz)");
  check_input(std::isfinite(spec.corner) && spec.corner >= 0.0, field + ".corner", spec.corner,
              "must be finite and >= 0 (Hz; 0: white)");
  check_input(std::isfinite(spec.step) && spec.step > 0.0, field + ".step", spec.step,
              "must be finite and > 0 (s)");
  const double count = std::ceil((end - start) / spec.step) + 2.0;
  check_input(count <= 1e8, field + ".step", spec.step,
              "gives more than 1e8 noise samples over the run; raise it");
  samples_.resize(static_cast<std::size_t>(count));
  std::mt19937_64 generator(spec.seed);
  std::normal_distribution<double> normal;
  const double sigma = std::sqrt(variance(spec));
  samples_[0] = 0.0;
  if (spec.corner > 0.0) {
    // x_{i+1} = a x_i + sqrt(1 - a^2) sigma xi: the low-pass sampled exactly
    const double a = std::exp(-2.0 * std::numbers::pi * spec.corner * spec.step);
    const double b = std::sqrt(1.0 - a * a) * sigma;
    for (std::size_t i = 1; i < samples_.size(); ++i)
      samples_[i] = a * samples_[i - 1] + b * normal(generator);
  } else {
    for (std::size_t i = 1; i < samples_.size(); ++i) samples_[i] = sigma * normal(generator);
  }
}

double SensorNoise::at(double t) const {
  if (samples_.empty() || t <= start_) return 0.0;
  const double k = (t - start_) / step_;
  const auto i = static_cast<std::size_t>(k);
  if (i + 1 >= samples_.size()) return samples_.back();
  const double f = k - static_cast<double>(i);
  return samples_[i] + f * (samples_[i + 1] - samples_[i]);
}

}  // namespace sepdyn
