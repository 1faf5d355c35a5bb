#include "sepdyn/analysis/stability_chart.hpp"

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "sepdyn/analysis/equilibrium.hpp"
#include "sepdyn/analysis/linearization.hpp"
#include "sepdyn/common/error.hpp"

namespace sepdyn {

StabilityChart stability_chart(const ScenarioAtPoint& scenario_at,
                               const ParameterAxis& x,
                               const ParameterAxis& y,
                               double time,
                               int threads) {
  StabilityChart chart;
  chart.x = x;
  chart.y = y;
  const std::vector<double> xs = x.values(), ys = y.values();
  chart.cells.resize(xs.size() * ys.size());
  const int workers = threads > 0 ? threads : oneapi::tbb::info::default_concurrency();
  oneapi::tbb::task_arena arena(workers);
  arena.execute([&] {
    oneapi::tbb::parallel_for(std::size_t{0}, chart.cells.size(), [&](std::size_t k) {
      ChartCell& c = chart.cells[k];
      c.x = xs[k % xs.size()];
      c.y = ys[k / xs.size()];
      try {
        const Scenario s = scenario_at(c.x, c.y);
        const Linearization lin = linearize(s, find_equilibrium(s, time), time);
        if (lin.eigenvalues.size() == 0) {
          c.failure = "no coordinate to linearise";
          return;
        }
        Eigen::Index i = 0;
        lin.eigenvalues.real().maxCoeff(&i);
        c.rightmost = lin.eigenvalues[i];
        c.ok = true;
      } catch (const SimulationError& e) {
        c.failure = e.what();
      }
    });
  });
  for (const ChartCell& c : chart.cells) {
    if (!c.ok) {
      ++chart.failed;
    } else if (c.rightmost.real() < 0.0) {
      ++chart.stable;
    } else {
      ++chart.unstable;
    }
  }
  return chart;
}

}  // namespace sepdyn
