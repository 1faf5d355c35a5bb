// 10 s of paper case 1 (the default scenario) and case 2 (betad = sin(pi t)), sampled every
// 0.01 s, at an accuracy of 1e-8 rad in every angle at every sample against a tight reference.
// For each integrator the set-up picks the loosest tolerance (or longest RK4 step) that reaches
// that accuracy, then times whole runs. Counters: the error reached and the work done.

#include <cmath>

#include <benchmark/benchmark.h>

#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

constexpr double kAccuracy = 1e-8;  // rad

double max_angle_error(const Trajectory& a, const Trajectory& b) {
  double e = 0.0;
  for (const char* c : {"th1", "th2", "th3"}) {
    for (std::size_t i = 0; i < a.num_rows(); ++i)
      e = std::max(e, std::abs(a.at(i, c) - b.at(i, c)));
  }
  return e;
}

Scenario scenario(int paper_case,
                  IntegratorKind kind,
                  double tolerance_or_step,
                  ErkMethod method = ErkMethod::Verner65) {
  Scenario s = paper_double_support_case(paper_case);
  s.simulation.integrator.kind = kind;
  s.simulation.integrator.erk_method = method;
  if (kind == IntegratorKind::Rk4) {
    s.simulation.integrator.fixed_step = tolerance_or_step;
  } else {
    s.simulation.integrator.relative_tolerance = tolerance_or_step;
    s.simulation.integrator.absolute_tolerance = tolerance_or_step;
  }
  return s;
}

const Trajectory& reference(int paper_case) {
  static Trajectory refs[3];
  if (refs[paper_case].num_rows() == 0) {
    refs[paper_case] = run(scenario(paper_case, IntegratorKind::ArkodeErk, 1e-14)).trajectory;
  }
  return refs[paper_case];
}

void BM_Simulate10s(benchmark::State& state,
                    int paper_case,
                    IntegratorKind kind,
                    ErkMethod method = ErkMethod::Verner65) {
  const Trajectory& ref = reference(paper_case);
  // loosest setting that meets the accuracy: tolerances 1e-5, 3.2e-6, 1e-6, ... (two a decade:
  // a decade's steps overstate the work by up to a third); RK4 steps 0.01/2^k
  const bool rk4 = kind == IntegratorKind::Rk4;
  double setting = rk4 ? 0.01 : 1e-5;
  double error = INFINITY;
  for (int i = 1; i <= 24; ++i) {
    error = max_angle_error(run(scenario(paper_case, kind, setting, method)).trajectory, ref);
    if (error <= kAccuracy) break;
    setting = rk4 ? 0.01 * std::pow(0.5, i) : 1e-5 * std::pow(10.0, -0.5 * i);
  }
  const Scenario s = scenario(paper_case, kind, setting, method);
  SimulationResult r;
  for (auto _ : state) {
    r = run(s);
    benchmark::DoNotOptimize(r.trajectory.num_rows());
  }
  state.counters["max_err_rad"] = error;
  state.counters[rk4 ? "step_s" : "tolerance"] = setting;
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(r.stats.rhs_evaluations);  // the solver's
  state.counters["model_evals"] = static_cast<double>(r.stats.model_evaluations);
  state.counters["samples"] = static_cast<double>(r.trajectory.num_rows());
}

BENCHMARK_CAPTURE(BM_Simulate10s, case1_arkode_erk, 1, IntegratorKind::ArkodeErk)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
    BM_Simulate10s, case1_arkode_dp54, 1, IntegratorKind::ArkodeErk, ErkMethod::DormandPrince54)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
    BM_Simulate10s, case1_arkode_f78, 1, IntegratorKind::ArkodeErk, ErkMethod::Fehlberg78)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case1_cvode_adams, 1, IntegratorKind::CvodeAdams)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case1_cvode_bdf, 1, IntegratorKind::CvodeBdf)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case1_rk4, 1, IntegratorKind::Rk4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case1_odeint_dopri5, 1, IntegratorKind::OdeintDopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case2_arkode_erk, 2, IntegratorKind::ArkodeErk)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
    BM_Simulate10s, case2_arkode_dp54, 2, IntegratorKind::ArkodeErk, ErkMethod::DormandPrince54)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
    BM_Simulate10s, case2_arkode_f78, 2, IntegratorKind::ArkodeErk, ErkMethod::Fehlberg78)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case2_cvode_adams, 2, IntegratorKind::CvodeAdams)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case2_cvode_bdf, 2, IntegratorKind::CvodeBdf)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case2_rk4, 2, IntegratorKind::Rk4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate10s, case2_odeint_dopri5, 2, IntegratorKind::OdeintDopri5)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sepdyn
