#include "sepdyn/analysis/stability.hpp"

#include <cmath>
#include <complex>

namespace sepdyn {

Stability assess(const Eigen::VectorXcd& eigenvalues) {
  Stability s;
  s.largest_real_part = -INFINITY;
  double scale = 1.0;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i)
    scale = std::max(scale, std::abs(eigenvalues[i]));
  const double band = 1e-9 * scale;
  double slowest = INFINITY;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    const std::complex<double> l = eigenvalues[i];
    s.largest_real_part = std::max(s.largest_real_part, l.real());
    slowest = std::min(slowest, -l.real());
    if (std::abs(l.real()) <= band) ++s.neutral;
    if (l.real() > band) s.unstable = true;
    const double wn = std::abs(l);
    s.natural_frequencies.push_back(wn);
    s.damping_ratios.push_back(wn > 0.0 ? -l.real() / wn : 1.0);
  }
  s.stable = !s.unstable && s.neutral == 0;
  s.settling_time = s.stable ? std::log(50.0) / slowest : INFINITY;
  return s;
}

const char* verdict(const Stability& s) {
  return s.stable ? "stable" : s.unstable ? "unstable" : "marginal";
}

}  // namespace sepdyn
