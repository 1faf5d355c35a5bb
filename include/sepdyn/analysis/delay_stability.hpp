#pragma once
/// \file
/// Stability of an equilibrium under delayed feedback. Linearised, delayed feedback gives the
/// delay-differential equation
/// \f[ \dot z(t) = A_0 z(t) + \sum_j A_j z(t - \tau_j) \f]
/// whose characteristic roots s solve
/// \f[ \det \Delta(s) = 0,\qquad \Delta(s) = sI - A_0 - \sum_j A_j e^{-s\tau_j}. \f]
/// There are infinitely many; the equilibrium is asymptotically stable when all lie left of
/// the imaginary axis, and only the rightmost few decide. They are found as the eigenvalues of
/// a Chebyshev collocation of the equation's infinitesimal generator on [-tau_max, 0] (the
/// spectral method of Breda, Maset and Vermiglio), each refined by Newton's method on
/// Delta(s) v = 0 (docs/senses.md).

#include <complex>
#include <vector>

#include <Eigen/Core>

namespace sepdyn {

struct DelayedSystem {
  Eigen::MatrixXd A0;              ///< the present state's part
  std::vector<double> delays;      ///< tau_j > 0, s
  std::vector<Eigen::MatrixXd> A;  ///< A_j, the part read tau_j ago
  /// The same system with every delay multiplied by `scale` (0: the undelayed A0 + sum A_j).
  DelayedSystem scaled(double scale) const;
  double longest_delay() const;
};

/// The smallest singular value of Delta(s): |Delta(s) v| / |v| at its best v, zero at a root.
double characteristic_residual(const DelayedSystem& system, std::complex<double> s);

/// The `count` rightmost characteristic roots (conjugates both listed), decreasing real part,
/// each refined by Newton to |Delta(s) v| < 1e-12 |v|; from a collocation on `nodes` Chebyshev
/// intervals. Without delays: the eigenvalues of A0 + sum A_j.
Eigen::VectorXcd characteristic_roots(const DelayedSystem& system, int count, int nodes = 32);

/// The smallest common scale of the delays at which the equilibrium loses stability.
struct DelayMargin {
  bool stable_without_delay = false;  ///< A0 + sum A_j is stable (else no margin: 0)
  bool found = false;                 ///< a crossing within the scanned scales
  double scale = 0.0;                 ///< the delays' factor at the crossing
  double delay = 0.0;                 ///< the longest delay there, s: the delay margin
  double frequency = 0.0;             ///< the crossing root's |imaginary part|, rad/s
  double max_scanned_delay = 0.0;     ///< the longest delay the scan reached, s
};

/// Scans the delays' scale over (0, max_scale] in `steps` steps by the rightmost root, then
/// bisects the first loss of stability to 1e-10 relative.
DelayMargin delay_margin(const DelayedSystem& system, double max_scale, int steps = 200);

}  // namespace sepdyn
