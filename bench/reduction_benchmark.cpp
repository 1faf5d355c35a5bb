// The paper's cost claim, measured: 10 s of case 1 and case 2 with the platform prescribed (the
// reduced system) and dynamic (I = 1e3 kg m^2, servo gain 1e10 critically damped, CVODE BDF for its
// stiffness), each at the loosest tolerance that keeps every support force within 1e-3 N of a tight
// prescribed reference. Compare the two times for the speed ratio (docs/reduction.md).

#include <cmath>
#include <sstream>

#include <benchmark/benchmark.h>

#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

constexpr double kForceAccuracy = 1e-3;  // N

std::string example(int paper_case) {
  return std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case" + std::to_string(paper_case) +
         ".yaml";
}

std::vector<std::string> dynamic_platform() {
  return {"base.spin.mode=dynamic", "base.spin.inertia=1e3",
          "base.spin.servo={gain: 1e10, kp: 1, kd: 6.32e-4}", "simulation.integrator=cvode-bdf"};
}

std::string text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

double max_force_error(const Trajectory& a, const Trajectory& b) {
  double e = 0.0;
  for (std::size_t c = 0; c < a.num_columns(); ++c) {
    const std::string& name = a.names()[c];
    if (name.find(".shear") == std::string::npos && name.find(".normal") == std::string::npos)
      continue;
    for (std::size_t i = 0; i < a.num_rows(); ++i)
      e = std::max(e, std::abs(a.at(i, c) - b.at(i, name)));
  }
  return e;
}

void BM_Reduction10s(benchmark::State& state, int paper_case, bool dynamic) {
  static Trajectory refs[3];
  if (refs[paper_case].num_rows() == 0) {
    refs[paper_case] =
        run(load_scenario(example(paper_case), {"simulation.integrator=arkode-erk",
                                                "simulation.rtol=1e-13", "simulation.atol=1e-13"})
                .scenario)
            .trajectory;
  }
  std::vector<std::string> base = dynamic ? dynamic_platform() : std::vector<std::string>{};
  double tolerance = 1e-4, error = INFINITY;
  for (int i = 0; i < 10; ++i, tolerance *= 0.1) {
    auto sets = base;
    sets.push_back("simulation.rtol=" + text(tolerance));
    sets.push_back("simulation.atol=" + text(tolerance));
    error = max_force_error(run(load_scenario(example(paper_case), sets).scenario).trajectory,
                            refs[paper_case]);
    if (error <= kForceAccuracy) break;
  }
  auto sets = base;
  sets.push_back("simulation.rtol=" + text(tolerance));
  sets.push_back("simulation.atol=" + text(tolerance));
  const ScenarioFile f = load_scenario(example(paper_case), sets);
  SimulationResult r;
  for (auto _ : state) {
    r = run(f.scenario);
    benchmark::DoNotOptimize(r.trajectory.num_rows());
  }
  state.counters["max_force_err_N"] = error;
  state.counters["tolerance"] = tolerance;
  state.counters["rhs_evals"] = static_cast<double>(r.stats.rhs_evaluations);
  state.counters["states"] = static_cast<double>(f.scenario.system->state_size());
}

BENCHMARK_CAPTURE(BM_Reduction10s, case1_prescribed, 1, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reduction10s, case1_dynamic, 1, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reduction10s, case2_prescribed, 2, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Reduction10s, case2_dynamic, 2, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sepdyn
