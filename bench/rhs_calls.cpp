// 10 000 right-hand sides of paper case 2 in double support, every angle changing between calls
// (BM_RhsDoubleSupportMoving's states), for profilers that count instructions
// (valgrind --tool=callgrind), where a timed benchmark's repetitions would blur the count.

#include <cstdio>

#include "rhs_states.hpp"

#include "sepdyn/sim/paper_cases.hpp"

int main() {
  namespace bench = sepdyn::bench;
  const sepdyn::Scenario s = sepdyn::paper_double_support_case(2);
  sepdyn::Workspace ws = s.system->make_workspace();
  Eigen::VectorXd x = bench::rhs_state(*s.system, s.q0), xdot(x.size());
  double t = 0.0, sign = 1.0, sum = 0.0;
  bool ok = true;
  for (int i = 0; i < 10000; ++i) {
    // one call per right-hand side: callgrind's inclusive count of rhs_call is that of 10 000
    ok = bench::rhs_call(*s.system, t, x.data(), xdot.data(), ws) && ok;
    sum += xdot[x.size() / 2 + 2];  // th1dd, so the calls are not dropped
    bench::advance(t, x, sign, true);
  }
  std::printf("10000 right-hand sides, mean th1dd %.6g rad/s^2\n", sum / 10000);
  return ok ? 0 : 1;
}
