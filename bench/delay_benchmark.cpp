// The delay-differential simulation's cost against the same run undelayed: the delayed inverted
// pendulum (examples/standing/delayed-pendulum.yaml, 20 s, 2001 samples), with its 0.2 s delay,
// a 0.05 s one, and none. The delayed runs step one at a time, record four history points per
// step, keep steps below the delay and restart at the delay's breakpoints.

#include <string>

#include <benchmark/benchmark.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

const std::string kFile =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/delayed-pendulum.yaml";

void BM_DelayedPendulum(benchmark::State& state, const char* integrator, const char* delay) {
  const ScenarioFile f = load_scenario(kFile, {std::string("simulation.integrator=") + integrator,
                                               std::string("controller.delay=") + delay});
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult r = run(f.scenario);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.trajectory.num_rows());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK_CAPTURE(BM_DelayedPendulum, bdf_none, "cvode-bdf", "0")
    ->Name("DelayedPendulum/cvode-bdf_undelayed")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DelayedPendulum, bdf_200ms, "cvode-bdf", "0.2")
    ->Name("DelayedPendulum/cvode-bdf_delay_0.2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DelayedPendulum, bdf_50ms, "cvode-bdf", "0.05")
    ->Name("DelayedPendulum/cvode-bdf_delay_0.05")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DelayedPendulum, erk_none, "arkode-erk", "0")
    ->Name("DelayedPendulum/arkode-erk_undelayed")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DelayedPendulum, erk_200ms, "arkode-erk", "0.2")
    ->Name("DelayedPendulum/arkode-erk_delay_0.2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DelayedPendulum, erk_50ms, "arkode-erk", "0.05")
    ->Name("DelayedPendulum/arkode-erk_delay_0.05")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sepdyn
