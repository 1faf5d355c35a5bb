#include "sepdyn/analysis/delay_stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

using Complex = std::complex<double>;

Eigen::MatrixXcd delta(const DelayedSystem& d, Complex s) {
  const Eigen::Index n = d.A0.rows();
  Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - d.A0.cast<Complex>();
  for (std::size_t j = 0; j < d.delays.size(); ++j) m -= std::exp(-s * d.delays[j]) * d.A[j];
  return m;
}

// d Delta / ds = I + sum tau_j A_j e^{-s tau_j}
Eigen::MatrixXcd delta_slope(const DelayedSystem& d, Complex s) {
  const Eigen::Index n = d.A0.rows();
  Eigen::MatrixXcd m = Eigen::MatrixXcd::Identity(n, n);
  for (std::size_t j = 0; j < d.delays.size(); ++j)
    m += (d.delays[j] * std::exp(-s * d.delays[j])) * d.A[j];
  return m;
}

// Newton on [Delta(s) v; c' v - 1] = 0 from s; false if it does not converge
bool refine(const DelayedSystem& d, Complex& s) {
  const Eigen::Index n = d.A0.rows();
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(delta(d, s), Eigen::ComputeFullV);
  Eigen::VectorXcd v = svd.matrixV().col(n - 1);
  const Eigen::VectorXcd c = v;  // the normalisation c^H v = 1
  Eigen::MatrixXcd jac(n + 1, n + 1);
  Eigen::VectorXcd f(n + 1);
  for (int it = 0; it < 30; ++it) {
    const Eigen::MatrixXcd m = delta(d, s);
    f.head(n) = m * v;
    f[n] = c.dot(v) - 1.0;
    const double scale = 1.0 + m.norm();
    if (f.norm() < 1e-13 * scale) return true;
    jac.topLeftCorner(n, n) = m;
    jac.topRightCorner(n, 1) = delta_slope(d, s) * v;
    jac.bottomLeftCorner(1, n) = c.adjoint();
    jac(n, n) = 0.0;
    const Eigen::VectorXcd step = jac.partialPivLu().solve(f);
    if (!step.allFinite()) return false;
    v -= step.head(n);
    s -= step[n];
  }
  return (delta(d, s) * v).norm() < 1e-9 * (1.0 + delta(d, s).norm()) * v.norm();
}

// the collocation of the generator: (N + 1) n unknowns, u at the Chebyshev nodes
// theta_i = tau_max (cos(i pi / N) - 1) / 2 of [-tau_max, 0]
Eigen::MatrixXd collocation(const DelayedSystem& d, int N) {
  const Eigen::Index n = d.A0.rows();
  const double tau = d.longest_delay();
  Eigen::VectorXd x(N + 1), c(N + 1);
  for (int i = 0; i <= N; ++i) {
    x[i] = std::cos(std::numbers::pi * i / N);
    c[i] = (i == 0 || i == N ? 2.0 : 1.0) * (i % 2 == 0 ? 1.0 : -1.0);
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(N + 1, N + 1);  // Chebyshev differentiation on [-1, 1]
  for (int i = 0; i <= N; ++i) {
    for (int j = 0; j <= N; ++j) {
      if (i != j) D(i, j) = (c[i] / c[j]) / (x[i] - x[j]);
    }
    D(i, i) = -D.row(i).sum();
  }
  D *= 2.0 / tau;  // d/dtheta
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero((N + 1) * n, (N + 1) * n);
  // row block 0: the equation itself, u'(0) = A0 u(0) + sum_j A_j u(-tau_j), u(-tau_j) by
  // barycentric Lagrange interpolation on the nodes
  M.topLeftCorner(n, n) = d.A0;
  for (std::size_t j = 0; j < d.delays.size(); ++j) {
    const double at = 2.0 * (-d.delays[j]) / tau + 1.0;  // in [-1, 1]
    Eigen::VectorXd w(N + 1);
    int hit = -1;
    for (int k = 0; k <= N; ++k) {
      if (std::abs(at - x[k]) < 1e-14) hit = k;
    }
    if (hit >= 0) {
      w.setZero();
      w[hit] = 1.0;
    } else {
      for (int k = 0; k <= N; ++k)
        w[k] = (k == 0 || k == N ? 0.5 : 1.0) * (k % 2 == 0 ? 1.0 : -1.0) / (at - x[k]);
      w /= w.sum();
    }
    for (int k = 0; k <= N; ++k) M.block(0, k * n, n, n) += w[k] * d.A[j];
  }
  // the other nodes: u'(theta_i) = sum_k D_ik u_k
  for (int i = 1; i <= N; ++i) {
    for (int k = 0; k <= N; ++k) {
      M.block(i * n, k * n, n, n) = D(i, k) * Eigen::MatrixXd::Identity(n, n);
    }
  }
  return M;
}

bool before(Complex a, Complex b) {  // rightmost first; the upper root of a pair first
  if (a.real() != b.real()) return a.real() > b.real();
  return a.imag() > b.imag();
}

}  // namespace

DelayedSystem DelayedSystem::scaled(double scale) const {
  DelayedSystem out;
  if (scale == 0.0) {
    out.A0 = A0;
    for (const auto& a : A) out.A0 += a;
    return out;
  }
  out = *this;
  for (double& t : out.delays) t *= scale;
  return out;
}

double DelayedSystem::longest_delay() const {
  return delays.empty() ? 0.0 : *std::max_element(delays.begin(), delays.end());
}

double characteristic_residual(const DelayedSystem& system, std::complex<double> s) {
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(delta(system, s)).singularValues();
  return sv[sv.size() - 1];
}

Eigen::VectorXcd characteristic_roots(const DelayedSystem& system, int count, int nodes) {
  SEPDYN_DEMAND(count > 0 && nodes >= 2);
  std::vector<Complex> found;
  if (system.delays.empty()) {
    const Eigen::VectorXcd e =
        Eigen::EigenSolver<Eigen::MatrixXd>(system.scaled(0.0).A0).eigenvalues();
    found.assign(e.data(), e.data() + e.size());
  } else {
    const Eigen::VectorXcd e =
        Eigen::EigenSolver<Eigen::MatrixXd>(collocation(system, nodes)).eigenvalues();
    std::vector<Complex> candidates(e.data(), e.data() + e.size());
    std::sort(candidates.begin(), candidates.end(), before);
    for (Complex s : candidates) {
      if (static_cast<int>(found.size()) >= count) break;
      if (!refine(system, s)) continue;  // a collocation artefact
      const bool known = std::any_of(found.begin(), found.end(), [&](Complex r) {
        return std::abs(r - s) < 1e-8 * (1.0 + std::abs(s));
      });
      if (!known) found.push_back(s);
    }
  }
  std::sort(found.begin(), found.end(), before);
  if (static_cast<int>(found.size()) > count) found.resize(static_cast<std::size_t>(count));
  Eigen::VectorXcd out(static_cast<Eigen::Index>(found.size()));
  for (std::size_t i = 0; i < found.size(); ++i) out[static_cast<Eigen::Index>(i)] = found[i];
  return out;
}

namespace {

// the rightmost root at the delays' scale
Complex rightmost(const DelayedSystem& system, double scale) {
  const Eigen::VectorXcd r = characteristic_roots(system.scaled(scale), 2);
  return r.size() > 0 ? r[0] : Complex(-INFINITY, 0.0);
}

}  // namespace

DelayMargin delay_margin(const DelayedSystem& system, double max_scale, int steps) {
  check_input(std::isfinite(max_scale) && max_scale > 0.0, "delay margin scale", max_scale,
              "must be finite and > 0");
  DelayMargin m;
  m.max_scanned_delay = max_scale * system.longest_delay();
  // marginal counts as lost: an undelayed root on the axis is not stability
  m.stable_without_delay = rightmost(system, 0.0).real() < 0.0;
  if (!m.stable_without_delay || system.delays.empty()) return m;
  double lo = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double c = max_scale * i / steps;
    if (rightmost(system, c).real() < 0.0) {
      lo = c;
      continue;
    }
    double hi = c;
    while (hi - lo > 1e-10 * hi) {
      const double mid = 0.5 * (lo + hi);
      (rightmost(system, mid).real() < 0.0 ? lo : hi) = mid;
    }
    m.found = true;
    m.scale = 0.5 * (lo + hi);
    m.delay = m.scale * system.longest_delay();
    m.frequency = std::abs(rightmost(system, hi).imag());
    return m;
  }
  return m;
}

}  // namespace sepdyn
