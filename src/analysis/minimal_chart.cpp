#include "sepdyn/analysis/minimal_chart.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sepdyn/common/error.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {
namespace {

Eigen::MatrixXd dynamic_columns(const System& system, const Eigen::MatrixXd& full) {
  const auto& dyn = system.dynamic_coordinates();
  Eigen::MatrixXd J(full.rows(), static_cast<Eigen::Index>(dyn.size()));
  for (std::size_t i = 0; i < dyn.size(); ++i)
    J.col(static_cast<Eigen::Index>(i)) = full.col(dyn[i]);
  return J;
}

void add_dynamic(const System& system, const Eigen::VectorXd& delta, Eigen::VectorXd& v) {
  const auto& dyn = system.dynamic_coordinates();
  for (std::size_t i = 0; i < dyn.size(); ++i) v[dyn[i]] += delta[static_cast<Eigen::Index>(i)];
}

Eigen::VectorXd dynamic_part(const System& system, const Eigen::VectorXd& v) {
  const auto& dyn = system.dynamic_coordinates();
  Eigen::VectorXd out(static_cast<Eigen::Index>(dyn.size()));
  for (std::size_t i = 0; i < dyn.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[dyn[i]];
  return out;
}

}  // namespace

Eigen::MatrixXd dynamic_constraint_jacobian(const System& system, const Eigen::VectorXd& q) {
  Eigen::VectorXd gap, rate;
  Eigen::MatrixXd full;
  active_constraint_rows(system, q, Eigen::VectorXd::Zero(q.size()), gap, rate, full);
  return dynamic_columns(system, full);
}

MinimalChart::MinimalChart(const Scenario& scenario,
                           const Eigen::VectorXd& q_star,
                           double time,
                           Eigen::VectorXd w_star)
    : system_(*scenario.system), q_star_(q_star), w_star_(std::move(w_star)), time_(time) {
  if (w_star_.size() == 0) w_star_ = Eigen::VectorXd::Zero(system_.num_controller_states());
  SEPDYN_DEMAND(w_star_.size() == system_.num_controller_states());
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q_star_.size());
  apply_prescribed_profiles(system_.model(), time_, q_star_, qd);
  const Eigen::MatrixXd J = dynamic_constraint_jacobian(system_, q_star_);
  const auto nd = static_cast<Eigen::Index>(system_.dynamic_coordinates().size());
  if (J.rows() == 0) {
    tangent_ = Eigen::MatrixXd::Identity(nd, nd);
    normal_.resize(nd, 0);
    return;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::Index rank = svd.rank();
  tangent_ = svd.matrixV().rightCols(nd - rank);
  normal_ = svd.matrixV().leftCols(rank);
}

bool MinimalChart::state(const Eigen::VectorXd& z, Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  const Eigen::Index k = size();
  q = q_star_;
  qd = Eigen::VectorXd::Zero(q_star_.size());
  apply_prescribed_profiles(system_.model(), time_, q, qd);
  add_dynamic(system_, tangent_ * z.head(k), q);
  Eigen::VectorXd gap, rate;
  Eigen::MatrixXd J;
  if (normal_.cols() > 0) {
    // Newton on the normal components eta: C(q* + N xi + Np eta) = 0
    bool converged = false;
    for (int iteration = 0; iteration < 30 && !converged; ++iteration) {
      active_constraint_rows(system_, q, qd, gap, rate, J);
      if (!gap.allFinite()) return false;
      converged = gap.cwiseAbs().maxCoeff() < 1e-13;
      if (converged) break;
      const Eigen::VectorXd step =
          (dynamic_columns(system_, J) * normal_).completeOrthogonalDecomposition().solve(-gap);
      add_dynamic(system_, normal_ * step, q);
    }
    if (!converged) return false;
  }
  add_dynamic(system_, tangent_ * z.segment(k, k), qd);  // z may carry controller states after
  if (normal_.cols() > 0) {
    // the rate condition J qd = 0 is linear in etad
    active_constraint_rows(system_, q, qd, gap, rate, J);
    const Eigen::VectorXd step =
        (dynamic_columns(system_, J) * normal_).completeOrthogonalDecomposition().solve(-rate);
    add_dynamic(system_, normal_ * step, qd);
  }
  return q.allFinite() && qd.allFinite();
}

Eigen::VectorXd MinimalChart::coordinates(const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& qd) const {
  const Eigen::Index k = size();
  Eigen::VectorXd z(2 * k);
  z.head(k) = tangent_.transpose() * dynamic_part(system_, q - q_star_);
  z.tail(k) = tangent_.transpose() * dynamic_part(system_, qd);
  return z;
}

bool MinimalChart::system_state(const Eigen::VectorXd& z, Eigen::VectorXd& x) const {
  const Eigen::Index k = size(), m = w_star_.size();
  SEPDYN_DEMAND(z.size() == 2 * k || z.size() == 2 * k + m);
  Eigen::VectorXd q, qd;
  if (!state(z.head(2 * k), q, qd)) return false;
  x = system_.make_state(q, qd);
  Eigen::VectorXd w = w_star_;
  if (z.size() == 2 * k + m) w += z.tail(m);
  x.segment(system_.controller_offset(), m) = w;
  return true;
}

bool MinimalChart::derivative(const Eigen::VectorXd& z,
                              Workspace& ws,
                              Eigen::VectorXd& zdot) const {
  Eigen::VectorXd x;
  if (!system_state(z, x)) return false;
  Eigen::VectorXd xdot(x.size());
  ws.modes = system_.initial_modes();
  if (!system_.derivative(time_, x.data(), xdot.data(), ws)) return false;
  const Eigen::Index k = size(), m = z.size() - 2 * k;
  const auto nd = static_cast<Eigen::Index>(system_.dynamic_coordinates().size());
  zdot.resize(2 * k + m);
  zdot.head(k) = tangent_.transpose() * xdot.head(nd);
  zdot.segment(k, k) = tangent_.transpose() * xdot.segment(nd, nd);
  zdot.tail(m) = xdot.segment(system_.controller_offset(), m);
  return zdot.allFinite();
}

ModeCheck MinimalChart::check_mode(const Workspace& ws) const {
  ModeCheck check;
  for (std::size_t c = 0; c < system_.contacts().size(); ++c) {
    const ContactMode mode = system_.initial_modes().mode[c];
    if (mode == ContactMode::Separated) continue;
    const Vector2 f = ws.constrained.contact_force[c];
    const char* why = nullptr;
    if (!(f[1] > 0.0)) {
      why = "normal force <= 0";
    } else if (mode == ContactMode::Stuck &&
               std::abs(f[0]) > system_.contacts()[c].spec.friction_static * f[1]) {
      why = "outside the friction cone";
    }
    if (why) return {false, static_cast<int>(c), why};
  }
  return check;
}

void require_free_motion(Eigen::Index dimension, const std::string& analysis, double time) {
  if (dimension > 0) return;
  throw SimulationError(analysis +
                            ": the contact mode leaves nothing free to move (the stuck contacts "
                            "hold every dynamic coordinate, and the controller has no states): "
                            "there is nothing to linearise. The contact forces at the "
                            "equilibrium, and their margins, are what keeps it",
                        time);
}

}  // namespace sepdyn
