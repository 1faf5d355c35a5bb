// 10 s of paper case 2 once (CVODE Adams, tolerance 1e-9, sampled every 0.01 s: the setting
// that reaches 1e-8 rad in simulation_benchmark.cpp), for profilers that count instructions
// (valgrind --tool=callgrind), where a timed benchmark's repetitions and set-up would blur
// the count. Prints the work done.

#include <cstdio>

#include "sepdyn/sim/paper_cases.hpp"

int main() {
  sepdyn::Scenario s = sepdyn::paper_double_support_case(2);
  s.simulation.integrator.kind = sepdyn::IntegratorKind::CvodeAdams;
  s.simulation.integrator.relative_tolerance = 1e-9;
  s.simulation.integrator.absolute_tolerance = 1e-9;
  const sepdyn::SimulationResult r = sepdyn::run(s);
  std::printf("steps %ld  right-hand sides %ld  samples %zu  %.3f ms\n", r.stats.steps,
              r.stats.rhs_evaluations, r.trajectory.num_rows(), r.wall_time * 1e3);
  return r.completed ? 0 : 1;
}
