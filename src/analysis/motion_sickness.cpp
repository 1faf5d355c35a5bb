#include "sepdyn/analysis/motion_sickness.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sepdyn {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A second-order section in s: (b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0), with the corner
// (rad/s) its bilinear transform is prewarped at.
struct Section {
  std::array<double, 3> b, a;  // coefficients of s^2, s, 1
  double corner;
};

// W_f (ISO 2631-1, Table 3 and Annex A): the band limits, the transition and the upward step
std::array<Section, 4> wf_sections() {
  const double w1 = 2 * kPi * 0.08, w2 = 2 * kPi * 0.63, w4 = 2 * kPi * 0.25, q4 = 0.86;
  const double w5 = 2 * kPi * 0.0625, q5 = 0.80, w6 = 2 * kPi * 0.1, q6 = 0.80;
  const double r = std::sqrt(2.0), step = (w5 / w6) * (w5 / w6);
  return {{
      {{1, 0, 0}, {1, r * w1, w1 * w1}, w1},               // high pass
      {{0, 0, w2 * w2}, {1, r * w2, w2 * w2}, w2},         // low pass
      {{0, 0, 1}, {1 / (w4 * w4), 1 / (q4 * w4), 1}, w4},  // a-v transition (f3 infinite)
      {{step / (w5 * w5), step / (q5 * w5), step}, {1 / (w6 * w6), 1 / (q6 * w6), 1}, w6},
  }};
}

std::complex<double> response(const Section& s, std::complex<double> x) {
  return (s.b[0] * x * x + s.b[1] * x + s.b[2]) / (s.a[0] * x * x + s.a[1] * x + s.a[2]);
}

// s = K (1 - z^-1) / (1 + z^-1), K = w / tan(w h / 2): exact at the corner w
struct Biquad {
  double b0, b1, b2, a1, a2;
  double z1 = 0.0, z2 = 0.0;
  Biquad(const Section& s, double h) {
    const double k = s.corner / std::tan(0.5 * s.corner * h), k2 = k * k;
    const double n0 = s.b[0] * k2 + s.b[1] * k + s.b[2], n1 = 2 * (s.b[2] - s.b[0] * k2),
                 n2 = s.b[0] * k2 - s.b[1] * k + s.b[2];
    const double d0 = s.a[0] * k2 + s.a[1] * k + s.a[2], d1 = 2 * (s.a[2] - s.a[0] * k2),
                 d2 = s.a[0] * k2 - s.a[1] * k + s.a[2];
    b0 = n0 / d0, b1 = n1 / d0, b2 = n2 / d0, a1 = d1 / d0, a2 = d2 / d0;
  }
  double operator()(double x) {  // transposed direct form II
    const double y = b0 * x + z1;
    z1 = b1 * x - a1 * y + z2;
    z2 = b2 * x - a2 * y;
    return y;
  }
};

}  // namespace

std::complex<double> motion_sickness_weighting(double frequency) {
  const std::complex<double> s(0.0, 2 * kPi * frequency);
  std::complex<double> h = 1.0;
  for (const Section& section : wf_sections()) h *= response(section, s);
  return h;
}

std::vector<double> weight_motion_sickness(const std::vector<double>& acceleration, double step) {
  std::vector<Biquad> filters;
  for (const Section& s : wf_sections()) filters.emplace_back(s, step);
  std::vector<double> out(acceleration.size());
  for (std::size_t i = 0; i < acceleration.size(); ++i) {
    double y = acceleration[i];
    for (Biquad& f : filters) y = f(y);
    out[i] = y;
  }
  return out;
}

double ohanlon_mccauley_incidence(double mean_abs_acceleration, double frequency, double gravity) {
  if (!(mean_abs_acceleration > 0.0) || !(frequency > 0.0)) return 0.0;
  const double lw = std::log10(frequency);
  const double mu = -0.819 + 2.32 * lw * lw;
  const double z = (std::log10(mean_abs_acceleration / gravity) - mu) / 0.4;
  return 50.0 * std::erfc(-z / std::sqrt(2.0));
}

MotionSickness motion_sickness(const std::vector<double>& time,
                               const std::vector<double>& acceleration,
                               double gravity) {
  MotionSickness out;
  const std::size_t n = std::min(time.size(), acceleration.size());
  if (n < 3 || !(time[n - 1] > time[0])) return out;
  // a uniform record at the typical (median) step: events add samples between output times
  std::vector<double> steps;
  for (std::size_t i = 1; i < n; ++i) steps.push_back(time[i] - time[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double h = steps[steps.size() / 2];
  if (!(h > 0.0)) return out;
  const auto count = static_cast<std::size_t>(std::floor((time[n - 1] - time[0]) / h + 1e-9)) + 1;
  std::vector<double> a(count);
  for (std::size_t k = 0, j = 0; k < count; ++k) {
    const double t = time[0] + static_cast<double>(k) * h;
    while (j + 2 < n && time[j + 1] <= t) ++j;
    const double span = time[j + 1] - time[j];
    const double u = span > 0.0 ? std::clamp((t - time[j]) / span, 0.0, 1.0) : 0.0;
    a[k] = acceleration[j] + u * (acceleration[j + 1] - acceleration[j]);
  }
  const std::vector<double> aw = weight_motion_sickness(a, h);
  // the frequency from the zero up-crossings: whole periods between the first and the last
  double sum_w = 0.0, sum_abs = 0.0, first_up = 0.0, last_up = 0.0;
  int upcrossings = 0;
  const std::size_t stride = (count + 499) / 500;
  for (std::size_t k = 0; k < count; ++k) {
    sum_w += aw[k] * aw[k];
    if (k % stride == 0 || k + 1 == count) {
      out.dose_time.push_back(time[0] + static_cast<double>(k) * h);
      out.dose.push_back(std::sqrt(sum_w * h));
    }
    sum_abs += std::abs(a[k]);
    if (k > 0 && a[k - 1] < 0.0 && a[k] >= 0.0) {
      const double t = (static_cast<double>(k) - a[k] / (a[k] - a[k - 1])) * h;
      if (upcrossings++ == 0) first_up = t;
      last_up = t;
    }
  }
  out.exposure = time[n - 1] - time[0];
  out.msdv = std::sqrt(sum_w * h);
  out.weighted_rms = std::sqrt(sum_w / static_cast<double>(count));
  out.vomiting_incidence = out.msdv / 3.0;
  out.mean_abs_acceleration = sum_abs / static_cast<double>(count);
  out.mean_frequency = upcrossings > 1 ? 2 * kPi * (upcrossings - 1) / (last_up - first_up) : 0.0;
  out.incidence_2h =
      ohanlon_mccauley_incidence(out.mean_abs_acceleration, out.mean_frequency, gravity);
  return out;
}

}  // namespace sepdyn
