// One right-hand side (kinematics, M, h, controller, Eq. 8 solve) of the paper biped.

#include <numbers>

#include <benchmark/benchmark.h>

#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

// keeps the call from being folded into the loop
[[gnu::noinline]] bool rhs_call(
    const System& s, double t, const double* x, double* xdot, Workspace& ws) {
  return s.derivative(t, x, xdot, ws);
}

// moving: alternate between two states 1e-9 rad apart, so every body's angle changes between
// calls (its sine and cosine are computed, as in an integration); still: the same state, the
// time advancing (only the base's angle changes)
void run_rhs(benchmark::State& state,
             const System& system,
             const Eigen::VectorXd& q,
             bool moving = false) {
  Workspace ws = system.make_workspace();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  qd[2] = 0.3;
  qd[5] = 1.0;
  Eigen::VectorXd x = system.make_state(q, qd), xdot(x.size());
  const Eigen::VectorXd step = Eigen::VectorXd::Constant(x.size(), 1e-9);
  double t = 0.0, sign = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rhs_call(system, t, x.data(), xdot.data(), ws));
    benchmark::DoNotOptimize(xdot.data());
    t += 1e-6;
    if (moving) {
      x += sign * step;
      sign = -sign;
    }
  }
}

void BM_RhsDoubleSupport(benchmark::State& state) {
  const Scenario s = paper_double_support_case(2);
  run_rhs(state, *s.system, s.q0);
}
BENCHMARK(BM_RhsDoubleSupport);

void BM_RhsDoubleSupportMoving(benchmark::State& state) {
  const Scenario s = paper_double_support_case(2);
  run_rhs(state, *s.system, s.q0, true);
}
BENCHMARK(BM_RhsDoubleSupportMoving);

void BM_RhsSingleSupport(benchmark::State& state) {
  const PaperBipedParameters p;
  Model model = paper_biped(p);
  auto pd = paper_hip_pd(model);
  const System system(std::move(model), paper_single_support(), std::move(pd));
  Eigen::VectorXd q(6);
  q << 0.0, p.l2 + p.k1, 0.0, std::numbers::pi, std::numbers::pi, 0.0;
  run_rhs(state, system, q);
}
BENCHMARK(BM_RhsSingleSupport);

}  // namespace
}  // namespace sepdyn
