// One right-hand side (kinematics, M, h, controller, Eq. 8 solve) of the paper biped.

#include <numbers>

#include "rhs_states.hpp"
#include <benchmark/benchmark.h>

#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

// moving: every angle changes between calls (bench::advance); still: the same state, the time
// advancing (only the base's angle changes, and the bodies keep their sines and cosines)
void run_rhs(benchmark::State& state,
             const System& system,
             const Eigen::VectorXd& q,
             bool moving = false) {
  Workspace ws = system.make_workspace();
  Eigen::VectorXd x = bench::rhs_state(system, q), xdot(x.size());
  double t = 0.0, sign = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bench::rhs_call(system, t, x.data(), xdot.data(), ws));
    benchmark::DoNotOptimize(xdot.data());
    bench::advance(t, x, sign, moving);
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
