#include "sepdyn/analysis/floquet.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sepdyn/analysis/minimal_chart.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {

Floquet floquet(const Scenario& scenario, double period, int settle_periods) {
  check_input(std::isfinite(period) && period > 0.0, "period", period, "must be > 0 (s)");
  const System& system = *scenario.system;
  check_input(system.num_controller_states() == 0, "controller", "states of its own (a filter)",
              "the periodic analysis follows the body's state alone; simulate this controller");
  const auto& dyn = system.dynamic_coordinates();
  const auto nd = static_cast<Eigen::Index>(dyn.size());
  // reach the periodic orbit
  SimulationOptions settle = scenario.simulation;
  settle.end_time = settle.start_time + settle_periods * period;
  settle.output_interval = period;
  const SimulationResult r = simulate(system, scenario.initial_state(), settle);
  if (!r.completed)
    throw SimulationError("Floquet: the settling run failed: " + r.error, r.failed_at);
  const double t0 = settle.end_time;
  Eigen::VectorXd q(system.model().num_coordinates()), qd(q.size());
  const Trajectory& tr = r.trajectory;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    q[k] = tr.at(tr.num_rows() - 1, 1 + static_cast<std::size_t>(k));
    qd[k] = tr.at(tr.num_rows() - 1, 1 + static_cast<std::size_t>(q.size() + k));
  }
  Floquet f;
  f.period = period;
  f.tangent = MinimalChart(scenario, q, t0).tangent();
  const Eigen::Index k = f.tangent.cols();
  require_free_motion(2 * k, "Floquet", t0);
  // one period's flow from the orbit point perturbed by (xi, xid), in minimal coordinates
  SimulationOptions one = scenario.simulation;
  one.start_time = t0;
  one.end_time = t0 + period;
  one.output_interval = period;
  auto flow = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd qs = q, qds = qd;
    const Eigen::VectorXd dq = f.tangent * z.head(k), dqd = f.tangent * z.tail(k);
    for (std::size_t i = 0; i < dyn.size(); ++i) {
      qs[dyn[i]] += dq[static_cast<Eigen::Index>(i)];
      qds[dyn[i]] += dqd[static_cast<Eigen::Index>(i)];
    }
    project_onto_constraints(system, qs, qds);
    const SimulationResult s = simulate(system, system.make_state(qs, qds), one);
    if (!s.completed)
      throw SimulationError("Floquet: a perturbed period failed: " + s.error, s.failed_at);
    const Trajectory& t = s.trajectory;
    Eigen::VectorXd dq_end(nd), dqd_end(nd);
    for (std::size_t i = 0; i < dyn.size(); ++i) {
      dq_end[static_cast<Eigen::Index>(i)] =
          t.at(t.num_rows() - 1, 1 + static_cast<std::size_t>(dyn[i])) - q[dyn[i]];
      dqd_end[static_cast<Eigen::Index>(i)] =
          t.at(t.num_rows() - 1, 1 + static_cast<std::size_t>(q.size() + dyn[i])) - qd[dyn[i]];
    }
    Eigen::VectorXd out(2 * k);
    out << f.tangent.transpose() * dq_end, f.tangent.transpose() * dqd_end;
    return out;
  };
  constexpr double kPerturbation = 1e-6;
  f.monodromy.resize(2 * k, 2 * k);
  for (Eigen::Index j = 0; j < 2 * k; ++j) {
    const Eigen::VectorXd e = kPerturbation * Eigen::VectorXd::Unit(2 * k, j);
    f.monodromy.col(j) = (flow(e) - flow(-e)) / (2 * kPerturbation);
  }
  f.multipliers = Eigen::EigenSolver<Eigen::MatrixXd>(f.monodromy).eigenvalues();
  for (Eigen::Index i = 0; i < f.multipliers.size(); ++i) {
    const double modulus = std::abs(f.multipliers[i]);
    if (modulus > 1.0 + kFloquetNeutralBand) f.unstable = true;
    if (std::abs(modulus - 1.0) <= kFloquetNeutralBand) ++f.neutral;
  }
  f.stable = !f.unstable && f.neutral == 0;
  return f;
}

const char* verdict(const Floquet& f) {
  return f.stable ? "stable" : f.unstable ? "unstable" : "marginal";
}

}  // namespace sepdyn
