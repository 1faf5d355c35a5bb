// 10 000 right-hand sides of paper case 2 in double support, every angle changing between calls
// (BM_RhsDoubleSupportMoving's states), for profilers that count instructions
// (valgrind --tool=callgrind), where a timed benchmark's repetitions would blur the count.

#include <cstdio>

#include "sepdyn/sim/paper_cases.hpp"

namespace {

// one call per right-hand side, so callgrind's inclusive count of it is the cost of 10 000
[[gnu::noinline]] bool rhs_call(
    const sepdyn::System& s, double t, const double* x, double* xdot, sepdyn::Workspace& ws) {
  return s.derivative(t, x, xdot, ws);
}

}  // namespace

int main() {
  const sepdyn::Scenario s = sepdyn::paper_double_support_case(2);
  sepdyn::Workspace ws = s.system->make_workspace();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(s.q0.size());
  qd[2] = 0.3;
  qd[5] = 1.0;
  Eigen::VectorXd x = s.system->make_state(s.q0, qd), xdot(x.size());
  double t = 0.0, sign = 1.0, sum = 0.0;
  bool ok = true;
  for (int i = 0; i < 10000; ++i) {
    ok = rhs_call(*s.system, t, x.data(), xdot.data(), ws) && ok;
    sum += xdot[x.size() / 2 + 2];  // th1dd, so the calls are not dropped
    t += 1e-6;
    x.array() += sign * 1e-9;
    sign = -sign;
  }
  std::printf("10000 right-hand sides, mean th1dd %.6g rad/s^2\n", sum / 10000);
  return ok ? 0 : 1;
}
