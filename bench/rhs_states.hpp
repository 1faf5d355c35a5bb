#pragma once
// The right-hand-side benchmarks' call and states, shared by rhs_benchmark.cpp (timed) and
// rhs_calls.cpp (counted by callgrind), so that the two measure the same thing.

#include <Eigen/Core>

#include "sepdyn/sim/system.hpp"

namespace sepdyn::bench {

/// One right-hand side, kept out of line so the call is not folded into the caller's loop.
[[gnu::noinline]] inline bool rhs_call(
    const System& s, double t, const double* x, double* xdot, Workspace& ws) {
  return s.derivative(t, x, xdot, ws);
}

/// The state at q with the torso turning (qd[2] = 0.3 rad/s) and the platform spinning
/// (qd[5] = 1 rad/s; prescribed, so dropped from the state).
inline Eigen::VectorXd rhs_state(const System& system, const Eigen::VectorXd& q) {
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  qd[2] = 0.3;
  qd[5] = 1.0;
  return system.make_state(q, qd);
}

/// Between calls the time advances by 1e-6 s and, when moving, every state entry steps by
/// +-1e-9 in turn, so every body's angle changes (its sine and cosine are computed, as in an
/// integration).
inline void advance(double& t, Eigen::VectorXd& x, double& sign, bool moving) {
  t += 1e-6;
  if (moving) {
    x.array() += sign * 1e-9;
    sign = -sign;
  }
}

}  // namespace sepdyn::bench
