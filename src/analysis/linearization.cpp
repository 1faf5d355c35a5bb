#include "sepdyn/analysis/linearization.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {
namespace {

constexpr double kStep = 1e-6;

// the active constraint rows' Jacobian over the dynamic coordinates at q
Eigen::MatrixXd constraint_jacobian(const System& system, const Eigen::VectorXd& q) {
  Eigen::VectorXd gap, rate;
  Eigen::MatrixXd full;
  active_constraint_rows(system, q, Eigen::VectorXd::Zero(q.size()), gap, rate, full);
  const auto& dyn = system.dynamic_coordinates();
  Eigen::MatrixXd J(full.rows(), static_cast<Eigen::Index>(dyn.size()));
  for (std::size_t i = 0; i < dyn.size(); ++i)
    J.col(static_cast<Eigen::Index>(i)) = full.col(dyn[i]);
  return J;
}

// orthonormal basis of the null space of J (all of R^n without constraints)
Eigen::MatrixXd null_space(const Eigen::MatrixXd& J, Eigen::Index n) {
  if (J.rows() == 0) return Eigen::MatrixXd::Identity(n, n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::Index rank = svd.rank();
  return svd.matrixV().rightCols(n - rank);
}

struct Evaluator {
  const Scenario& s;
  double t;
  Eigen::VectorXd q0;  // the point the tangent basis belongs to
  Eigen::MatrixXd N;
  Eigen::VectorXd du = Eigen::VectorXd();  // added actuator inputs
  // minimal accelerations at (xi, xid)
  Eigen::VectorXd operator()(const Eigen::VectorXd& xi, const Eigen::VectorXd& xid) const {
    const System& system = *s.system;
    const auto& dyn = system.dynamic_coordinates();
    Eigen::VectorXd q = q0, qd = Eigen::VectorXd::Zero(q0.size());
    const Eigen::VectorXd dq = N * xi, dqd = N * xid;
    for (std::size_t i = 0; i < dyn.size(); ++i) {
      q[dyn[i]] += dq[static_cast<Eigen::Index>(i)];
      qd[dyn[i]] = dqd[static_cast<Eigen::Index>(i)];
    }
    apply_base_profiles(system.model(), t, q, qd);
    project_onto_constraints(system, q, qd);
    Workspace ws = system.make_workspace();
    if (du.size() > 0) ws.u_offset = du;
    const Eigen::VectorXd x = system.make_state(q, qd);
    Eigen::VectorXd xdot(x.size());
    if (!system.derivative(t, x.data(), xdot.data(), ws)) {
      throw SimulationError("linearisation: the dynamics cannot be evaluated near the equilibrium",
                            t);
    }
    const auto nd = static_cast<Eigen::Index>(dyn.size());
    return N.transpose() * xdot.segment(nd, nd);
  }
};

}  // namespace

Equilibrium find_equilibrium(const Scenario& scenario, double time) {
  const System& system = *scenario.system;
  Eigen::VectorXd q = scenario.q0, qd = Eigen::VectorXd::Zero(q.size());
  apply_base_profiles(system.model(), time, q, qd);
  project_onto_constraints(system, q, qd);
  Equilibrium eq;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::MatrixXd N =
        null_space(constraint_jacobian(system, q),
                   static_cast<Eigen::Index>(system.dynamic_coordinates().size()));
    const Evaluator f{scenario, time, q, N};
    const Eigen::Index k = N.cols();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
    const Eigen::VectorXd a = f(zero, zero);
    eq.residual = a.size() ? a.cwiseAbs().maxCoeff() : 0.0;
    eq.iterations = iteration;
    if (eq.residual < 1e-10) break;
    Eigen::MatrixXd J(k, k);
    for (Eigen::Index j = 0; j < k; ++j) {
      const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(k, j);
      J.col(j) = (f(e, zero) - f(-e, zero)) / (2 * kStep);
    }
    const Eigen::VectorXd step = -J.fullPivLu().solve(a);
    const Eigen::VectorXd dq = N * step;
    const auto& dyn = system.dynamic_coordinates();
    for (std::size_t i = 0; i < dyn.size(); ++i) q[dyn[i]] += dq[static_cast<Eigen::Index>(i)];
    project_onto_constraints(system, q, qd);
  }
  if (!(eq.residual < 1e-8)) {
    throw SimulationError("no equilibrium found near the initial state (residual " +
                              std::to_string(eq.residual) + " after 50 Newton steps)",
                          time);
  }
  eq.q = q;
  Workspace ws = system.make_workspace();
  const Eigen::VectorXd x = system.make_state(q, qd);
  Eigen::VectorXd xdot(x.size());
  system.derivative(time, x.data(), xdot.data(), ws);
  eq.contact_force = ws.constrained.contact_force;
  eq.u = ws.u;
  return eq;
}

Linearization linearize(const Scenario& scenario, const Equilibrium& eq, double time) {
  const System& system = *scenario.system;
  Linearization lin;
  lin.tangent = null_space(constraint_jacobian(system, eq.q),
                           static_cast<Eigen::Index>(system.dynamic_coordinates().size()));
  const Evaluator f{scenario, time, eq.q, lin.tangent};
  const Eigen::Index k = lin.tangent.cols();
  lin.A = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  lin.A.topRightCorner(k, k).setIdentity();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::VectorXd e = kStep * Eigen::VectorXd::Unit(k, j);
    lin.A.block(k, j, k, 1) = (f(e, zero) - f(-e, zero)) / (2 * kStep);
    lin.A.block(k, k + j, k, 1) = (f(zero, e) - f(zero, -e)) / (2 * kStep);
  }
  // input matrix: the minimal accelerations' response to each actuator input
  const int nu = system.model().num_actuators();
  lin.B = Eigen::MatrixXd::Zero(2 * k, nu);
  for (int a = 0; a < nu; ++a) {
    Evaluator fp = f, fm = f;
    fp.du = Eigen::VectorXd::Zero(nu);
    fm.du = Eigen::VectorXd::Zero(nu);
    fp.du[a] = kStep;
    fm.du[a] = -kStep;
    lin.B.block(k, a, k, 1) = (fp(zero, zero) - fm(zero, zero)) / (2 * kStep);
  }
  lin.eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(lin.A).eigenvalues();
  return lin;
}

Stability assess(const Eigen::VectorXcd& eigenvalues) {
  Stability s;
  s.largest_real_part = -INFINITY;
  double slowest = INFINITY;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    const std::complex<double> l = eigenvalues[i];
    s.largest_real_part = std::max(s.largest_real_part, l.real());
    slowest = std::min(slowest, -l.real());
    const double wn = std::abs(l);
    s.natural_frequencies.push_back(wn);
    s.damping_ratios.push_back(wn > 0.0 ? -l.real() / wn : 1.0);
  }
  s.stable = s.largest_real_part < 0.0;
  s.settling_time = s.stable ? std::log(50.0) / slowest : INFINITY;
  return s;
}

nlohmann::json analysis_json(const Scenario& scenario,
                             const Equilibrium& eq,
                             const Linearization& lin,
                             const Stability& st) {
  const System& system = *scenario.system;
  const Model& model = system.model();
  nlohmann::json j;
  nlohmann::json q;
  for (int k = 0; k < model.num_coordinates(); ++k) q[model.coordinates()[k].name] = eq.q[k];
  j["equilibrium"]["q"] = q;
  j["equilibrium"]["residual"] = eq.residual;
  nlohmann::json forces, u;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    forces[system.contacts()[c].spec.name] = {{"shear_N", eq.contact_force[c][0]},
                                              {"normal_N", eq.contact_force[c][1]}};
  }
  for (int a = 0; a < model.num_actuators(); ++a) u[model.actuators()[a].name] = eq.u[a];
  j["equilibrium"]["contact_forces"] = forces;
  j["equilibrium"]["actuators_Nm"] = u;
  j["minimal_coordinates"] = lin.tangent.cols();
  nlohmann::json eig = nlohmann::json::array();
  for (Eigen::Index i = 0; i < lin.eigenvalues.size(); ++i) {
    eig.push_back(
        {{"real", lin.eigenvalues[i].real()},
         {"imag", lin.eigenvalues[i].imag()},
         {"damping_ratio", st.damping_ratios[static_cast<std::size_t>(i)]},
         {"natural_frequency_rad_s", st.natural_frequencies[static_cast<std::size_t>(i)]}});
  }
  j["eigenvalues"] = eig;
  j["stable"] = st.stable;
  j["largest_real_part"] = st.largest_real_part;
  j["predicted_settling_time_s"] =
      std::isfinite(st.settling_time) ? nlohmann::json(st.settling_time) : nlohmann::json();
  j["settling_definition"] = "ln(50) / (slowest decay rate): 2 % of the slowest mode's envelope";
  return j;
}

}  // namespace sepdyn

namespace sepdyn {

Floquet floquet(const Scenario& scenario, double period, int settle_periods) {
  check_input(std::isfinite(period) && period > 0.0, "period", period, "must be > 0 (s)");
  const System& system = *scenario.system;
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
  f.tangent = null_space(constraint_jacobian(system, q), nd);
  const Eigen::Index k = f.tangent.cols();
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
  f.stable = true;
  for (Eigen::Index i = 0; i < f.multipliers.size(); ++i)
    f.stable = f.stable && std::abs(f.multipliers[i]) < 1.0;
  return f;
}

}  // namespace sepdyn

namespace sepdyn {

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A,
                           const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  check_input(A.cols() == n && B.rows() == n && Q.rows() == n && Q.cols() == n &&
                  R.rows() == B.cols() && R.cols() == B.cols(),
              "lqr", "sizes", "A n x n, B n x m, Q n x n, R m x m");
  const Eigen::MatrixXd G = B * R.llt().solve(B.transpose());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> es(H);
  Eigen::MatrixXcd V(2 * n, n);
  Eigen::Index found = 0;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const double re = es.eigenvalues()[i].real();
    check_input(std::abs(re) > 1e-9 * (1.0 + std::abs(es.eigenvalues()[i])), "lqr",
                "an eigenvalue on the imaginary axis",
                "(A, B) must be stabilisable and (A, Q) detectable");
    if (re < 0.0 && found < n) V.col(found++) = es.eigenvectors().col(i);
  }
  check_input(found == n, "lqr", found, "the Hamiltonian must have n stable eigenvalues");
  const Eigen::MatrixXcd X = V.bottomRows(n) * V.topRows(n).inverse();
  const Eigen::MatrixXd Xr = X.real();
  return 0.5 * (Xr + Xr.transpose());
}

Eigen::MatrixXd lqr(const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R) {
  return R.llt().solve(B.transpose() * solve_care(A, B, Q, R));
}

}  // namespace sepdyn

namespace sepdyn {

DesignedFeedback design_lqr(const Scenario& scenario,
                            const Equilibrium& eq,
                            const Linearization& lin,
                            double q_weight,
                            double r_weight,
                            const std::vector<int>& actuators) {
  check_input(q_weight > 0.0, "--q", q_weight, "must be > 0");
  check_input(r_weight > 0.0, "--r", r_weight, "must be > 0");
  const System& system = *scenario.system;
  const Model& model = system.model();
  const Eigen::Index k = lin.tangent.cols(), m = static_cast<Eigen::Index>(actuators.size());
  check_input(m > 0, "--actuators", 0, "at least one actuator");
  Eigen::MatrixXd B(2 * k, m);
  for (Eigen::Index a = 0; a < m; ++a) B.col(a) = lin.B.col(actuators[static_cast<std::size_t>(a)]);
  const Eigen::MatrixXd K = lqr(lin.A, B, q_weight * Eigen::MatrixXd::Identity(2 * k, 2 * k),
                                r_weight * Eigen::MatrixXd::Identity(m, m));
  DesignedFeedback d;
  const int n = model.num_coordinates(), nu = model.num_actuators();
  d.kp = Eigen::MatrixXd::Zero(nu, n);
  d.kd = Eigen::MatrixXd::Zero(nu, n);
  d.reference = eq.q;
  d.offset = Eigen::VectorXd::Zero(nu);
  const auto& dyn = system.dynamic_coordinates();
  const Eigen::MatrixXd Kq = K.leftCols(k) * lin.tangent.transpose();
  const Eigen::MatrixXd Kqd = K.rightCols(k) * lin.tangent.transpose();
  for (Eigen::Index a = 0; a < m; ++a) {
    const int row = actuators[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i < dyn.size(); ++i) {
      d.kp(row, dyn[i]) = Kq(a, static_cast<Eigen::Index>(i));
      d.kd(row, dyn[i]) = Kqd(a, static_cast<Eigen::Index>(i));
    }
  }
  return d;
}

}  // namespace sepdyn
