#include "sepdyn/analysis/equilibrium.hpp"

#include <Eigen/Dense>

#include "sepdyn/analysis/minimal_chart.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {

Equilibrium find_equilibrium(const Scenario& scenario, double time) {
  constexpr double kStep = 1e-6;
  // pivots of the residuals' Jacobian below this fraction of the largest are taken as zero
  constexpr double kNeutral = 1e-7;
  const System& system = *scenario.system;
  // a dynamic base coordinate that moves (a servo tracking a turning target, a platform given a
  // spin) has no state at rest: the equilibrium would be a relative one, which is not built
  for (const int k : system.dynamic_coordinates()) {
    const Coordinate& c = system.model().coordinates()[static_cast<std::size_t>(k)];
    if (c.base < 0) continue;
    const double rate = system.model()
                            .base_coordinates()[static_cast<std::size_t>(c.base)]
                            .spec.profile.sample(time)
                            .rate;
    if (rate != 0.0) {
      throw SimulationError("no equilibrium at rest: the dynamic base coordinate '" + c.name +
                                "' moves (its profile's rate is " + std::to_string(rate) +
                                " at t = " + std::to_string(time) +
                                " s); analyse the prescribed base (the reduction), or give it a "
                                "profile at rest",
                            time);
    }
  }
  Eigen::VectorXd q = scenario.q0, qd = Eigen::VectorXd::Zero(q.size());
  apply_base_profiles(system.model(), time, q, qd);
  project_onto_constraints(system, q, qd);
  Equilibrium eq;
  Workspace ws = system.make_workspace();
  // the controller's own states (its filters) are unknowns too, their rates residuals: they
  // start settled on their signals at the initial state
  const Eigen::Index m = system.num_controller_states();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m);
  if (m > 0) {
    Eigen::VectorXd x = system.make_state(q, qd);
    if (!system.start_controller_states(time, x.data(), ws)) {
      throw SimulationError("equilibrium: the dynamics cannot be evaluated at the initial state",
                            time);
    }
    w = x.segment(system.controller_offset(), m);
  }
  // the minimal accelerations and the controller states' rates at z = [xi, xid, dw]
  auto residuals = [&](const MinimalChart& chart, const Eigen::VectorXd& z) {
    Eigen::VectorXd zdot;
    if (!chart.derivative(z, ws, zdot)) {
      throw SimulationError("equilibrium: the dynamics cannot be evaluated near the initial state",
                            time);
    }
    return Eigen::VectorXd(zdot.tail(chart.size() + m));
  };
  bool left_manifold = false;
  for (int iteration = 0; iteration < 50; ++iteration) {
    // a fresh chart at every iterate: its tangent is exact there
    const MinimalChart chart(scenario, q, time, w);
    const Eigen::Index k = chart.size();
    const Eigen::VectorXd origin = Eigen::VectorXd::Zero(2 * k + m);
    const Eigen::VectorXd a = residuals(chart, origin);
    eq.residual = a.size() ? a.cwiseAbs().maxCoeff() : 0.0;
    eq.iterations = iteration;
    if (eq.residual < 1e-10) break;
    // over xi and dw (the rates held at 0)
    Eigen::MatrixXd J(k + m, k + m);
    for (Eigen::Index j = 0; j < k + m; ++j) {
      const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(2 * k + m, j < k ? j : k + j);
      J.col(j) = (residuals(chart, e) - residuals(chart, -e)) / (2 * kStep);
    }
    // a direction that nothing restores (a board free to roll, a wheel on a slope) has a
    // column of difference noise, about 1e-9 of the others: it is no direction to step in (a
    // neutral one keeps its coordinate; a pushed one leaves a residual, reported below)
    Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    lu.setThreshold(kNeutral);
    const Eigen::VectorXd step = -lu.solve(a);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * k);
    z.head(k) = step.head(k);
    if (!step.allFinite() || !chart.state(z, q, qd)) {
      left_manifold = true;
      break;
    }
    qd.setZero();
    w += step.tail(m);
  }
  if (!(eq.residual < 1e-8)) {
    std::string held;
    for (std::size_t c = 0; c < system.contacts().size(); ++c) {
      held += (held.empty() ? "" : ", ") + system.contacts()[c].spec.name + " " +
              to_string(system.initial_modes().mode[c]);
    }
    throw SimulationError(
        "no equilibrium found near the initial state (largest minimal acceleration " +
            std::to_string(eq.residual) + " 1/s^2 after " + std::to_string(eq.iterations + 1) +
            " Newton steps) of the contact mode (" +
            (held.empty() ? std::string("no contacts") : held) +
            "): an equilibrium needs a steady disturbance and a stance the held contacts can "
            "support" +
            (left_manifold ? " (the last Newton step left what the contacts can hold)" : ""),
        time);
  }
  eq.q = q;
  eq.controller_states = w;
  Eigen::VectorXd x = system.make_state(q, Eigen::VectorXd::Zero(q.size()));
  x.segment(system.controller_offset(), m) = w;
  Trajectory one = make_trajectory(system);
  record_sample(system, time, x, ws, one);
  eq.contact_force = ws.constrained.contact_force;
  eq.u = ws.u;
  eq.centre_of_pressure = system.contacts().empty() ? std::nan("") : one.at(0, one.column("cop_x"));
  return eq;
}

}  // namespace sepdyn
