#include "sepdyn/analysis/linearization.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sepdyn/analysis/minimal_chart.hpp"
#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

constexpr double kStep = 1e-6;

// the recorded signals at z with inputs du added
class Signals {
 public:
  Signals(const MinimalChart& chart, const std::vector<std::string>& names)
      : chart_(chart), ws_(chart.system().make_workspace()), row_(make_trajectory(chart.system())) {
    for (const auto& n : names) {
      try {
        columns_.push_back(row_.column(n));
      } catch (const InputError&) {
        std::string known;
        for (const auto& c : row_.names()) known += (known.empty() ? "" : ", ") + c;
        throw InputError(detail::field_message("--outputs", "'" + n + "'",
                                               "a column of timeseries.csv: " + known));
      }
    }
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& z, const Eigen::VectorXd& du) {
    Eigen::VectorXd x;
    if (!chart_.system_state(z, x)) {
      throw SimulationError("linearisation: the contacts cannot hold near the equilibrium",
                            chart_.time());
    }
    ws_.modes = chart_.system().initial_modes();
    ws_.u_offset = du;
    Trajectory one = row_;
    record_sample(chart_.system(), chart_.time(), x, ws_, one);
    Eigen::VectorXd y(static_cast<Eigen::Index>(columns_.size()));
    for (std::size_t i = 0; i < columns_.size(); ++i)
      y[static_cast<Eigen::Index>(i)] = one.at(0, columns_[i]);
    return y;
  }

 private:
  const MinimalChart& chart_;
  Workspace ws_;
  Trajectory row_;  // empty, with the columns
  std::vector<std::size_t> columns_;
};

// The past a delayed controller reads during the linearisation: the equilibrium, except the
// state read `probe_delay` ago, which is the probe's (the controller's states' rates are 0 at
// the equilibrium, and the probe's are those of its offset, which a past's rate would not see).
class ProbedPast final : public DelayedCoordinates {
 public:
  explicit ProbedPast(const MinimalChart& chart) {
    Eigen::VectorXd q, qd;
    SEPDYN_DEMAND(chart.state(Eigen::VectorXd::Zero(2 * chart.size()), q, qd));
    q_eq_ = q;
    qd_eq_ = qd;
    w_eq_ = chart.controller_states();
    wd_ = VectorN::Zero(w_eq_.size());
  }
  void probe(double delay, const VectorN& q, const VectorN& qd, const VectorN& w) {
    delay_ = delay;
    q_ = q;
    qd_ = qd;
    w_ = w;
  }
  void at(double now, double s, VectorN& q, VectorN& qd) const override {
    q = probed(now, s) ? q_ : q_eq_;
    qd = probed(now, s) ? qd_ : qd_eq_;
  }
  void states_at(double now, double s, VectorN& w, VectorN& wd) const override {
    w = probed(now, s) ? w_ : w_eq_;
    wd = wd_;
  }

 private:
  bool probed(double now, double s) const {
    return std::abs((now - s) - delay_) <= 1e-12 * std::max(1.0, std::abs(now));
  }
  VectorN q_eq_, qd_eq_, w_eq_, wd_, q_, qd_, w_;
  double delay_ = -1.0;
};

}  // namespace

DelayedSystem Linearization::delayed() const {
  DelayedSystem d;
  d.A0 = delays.empty() ? A : A_present;
  d.delays = delays;
  d.A = A_delayed;
  return d;
}

Linearization linearize(const Scenario& scenario,
                        const Equilibrium& eq,
                        double time,
                        const std::vector<std::string>& outputs) {
  const System& system = *scenario.system;
  const MinimalChart chart(scenario, eq.q, time, eq.controller_states);
  Linearization lin;
  lin.tangent = chart.tangent();
  // z = [xi, xid] and the controller's own states' offsets, if it has any
  const Eigen::Index k = chart.size(), n = 2 * k + chart.num_controller_states();
  require_free_motion(n, "linearisation", time);
  const int nu = system.model().num_actuators();
  Workspace ws = system.make_workspace();
  auto f = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& du) {
    ws.u_offset = du;
    Eigen::VectorXd zdot;
    if (!chart.derivative(z, ws, zdot)) {
      throw SimulationError("linearisation: the dynamics cannot be evaluated near the equilibrium",
                            time);
    }
    return zdot;
  };
  const Eigen::VectorXd z0 = Eigen::VectorXd::Zero(n), u0 = Eigen::VectorXd::Zero(nu);
  lin.A.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(n, j);
    lin.A.col(j) = (f(e, u0) - f(-e, u0)) / (2 * kStep);
  }
  // the position rows are exactly [0 I]: xid is a coordinate
  lin.A.topRows(k).setZero();
  lin.A.block(0, k, k, k).setIdentity();
  lin.B.resize(n, nu);
  for (int a = 0; a < nu; ++a) {
    const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(nu, a);
    lin.B.col(a) = (f(z0, e) - f(z0, -e)) / (2 * kStep);
  }
  lin.B.topRows(k).setZero();
  lin.outputs = outputs;
  Signals y(chart, outputs);
  const auto ny = static_cast<Eigen::Index>(outputs.size());
  lin.output_values = y(z0, u0);
  lin.C.resize(ny, n);
  lin.D.resize(ny, nu);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(n, j);
    lin.C.col(j) = (y(e, u0) - y(-e, u0)) / (2 * kStep);
  }
  for (int a = 0; a < nu; ++a) {
    const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(nu, a);
    lin.D.col(a) = (y(z0, e) - y(z0, -e)) / (2 * kStep);
  }
  lin.eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(lin.A).eigenvalues();
  lin.delays = system.controller().delays();
  if (!lin.delays.empty()) {
    // each part by central differences of the state read that long ago, the rest held at the
    // equilibrium
    ProbedPast past(chart);
    ws.past = &past;
    const auto probe_at = [&](double delay, const Eigen::VectorXd& dz) {
      Eigen::VectorXd q, qd;
      if (!chart.state(dz, q, qd)) {
        throw SimulationError("linearisation: the contacts cannot hold near the equilibrium", time);
      }
      const Eigen::VectorXd w = chart.controller_states() + dz.tail(chart.num_controller_states());
      past.probe(delay, q, qd, w);
      return f(z0, u0);
    };
    for (double delay : lin.delays) {
      Eigen::MatrixXd Aj(n, n);
      for (Eigen::Index j = 0; j < n; ++j) {
        const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(n, j);
        Aj.col(j) = (probe_at(delay, e) - probe_at(delay, -e)) / (2 * kStep);
      }
      Aj.topRows(k).setZero();
      lin.A_delayed.push_back(Aj);
    }
    past.probe(-1.0, VectorN::Zero(0), VectorN::Zero(0), VectorN::Zero(0));
    lin.A_present.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(n, j);
      lin.A_present.col(j) = (f(e, u0) - f(-e, u0)) / (2 * kStep);
    }
    lin.A_present.topRows(k).setZero();
    lin.A_present.block(0, k, k, k).setIdentity();
    lin.eigenvalues = characteristic_roots(lin.delayed(), static_cast<int>(n));
  }
  return lin;
}

}  // namespace sepdyn
