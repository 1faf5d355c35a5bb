#include "sepdyn/sim/initial_state.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/QR>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {
void active_constraint_rows(const System& system,
                            const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd,
                            Eigen::VectorXd& gap,
                            Eigen::VectorXd& rate,
                            Eigen::MatrixXd& J) {
  const Model& model = system.model();
  Data data(model);
  forward_kinematics(model, data, q, qd);
  std::vector<double> g, v;
  std::vector<Eigen::RowVectorXd> rows;
  ContactKinematics k;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const ContactMode mode = system.initial_modes().mode[c];
    if (mode == ContactMode::Separated) continue;
    contact_kinematics(model, data, system.contacts()[c], k);
    for (int axis = mode == ContactMode::Stuck ? 0 : 1; axis < 2; ++axis) {
      g.push_back(k.gap[axis]);
      v.push_back(k.gap_rate[axis]);
      rows.push_back(k.jacobian.row(axis));
    }
  }
  gap = Eigen::Map<Eigen::VectorXd>(g.data(), static_cast<Eigen::Index>(g.size()));
  rate = Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  J.resize(static_cast<Eigen::Index>(rows.size()), q.size());
  for (std::size_t r = 0; r < rows.size(); ++r) J.row(static_cast<Eigen::Index>(r)) = rows[r];
}

namespace {

void apply_profiles(
    const Model& model, double t, bool prescribed_only, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  for (const BaseCoordinate& b : model.base_coordinates()) {
    if (prescribed_only && b.spec.mode != BaseMode::Prescribed) continue;
    const ProfileSample s = b.spec.profile.sample(t);
    q[b.index] = s.value;
    qd[b.index] = s.rate;
  }
}

}  // namespace

void apply_base_profiles(const Model& model, double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  apply_profiles(model, t, false, q, qd);
}

void apply_prescribed_profiles(const Model& model,
                               double t,
                               Eigen::VectorXd& q,
                               Eigen::VectorXd& qd) {
  apply_profiles(model, t, true, q, qd);
}

ConstraintResidual constraint_residual(const System& system,
                                       const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd) {
  const Model& model = system.model();
  Data data(model);
  forward_kinematics(model, data, q, qd);
  ConstraintResidual r;
  std::ostringstream detail;
  detail.precision(6);
  ContactKinematics k;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const ContactMode mode = system.initial_modes().mode[c];
    if (mode == ContactMode::Separated) continue;
    contact_kinematics(model, data, system.contacts()[c], k);
    const int first = mode == ContactMode::Stuck ? 0 : 1;
    double p = 0.0, v = 0.0;
    for (int axis = first; axis < 2; ++axis) {
      p = std::max(p, std::abs(k.gap[axis]));
      v = std::max(v, std::abs(k.gap_rate[axis]));
    }
    r.position = std::max(r.position, p);
    r.velocity = std::max(r.velocity, v);
    detail << (detail.tellp() > 0 ? "; " : "") << system.contacts()[c].spec.name << ": gap ["
           << k.gap[0] << ", " << k.gap[1] << "] m, rate [" << k.gap_rate[0] << ", "
           << k.gap_rate[1] << "] m/s";
  }
  r.detail = detail.str();
  return r;
}

void project_onto_constraints(const System& system, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const auto& dyn = system.dynamic_coordinates();
  Eigen::VectorXd gap, rate;
  Eigen::MatrixXd J;
  auto dynamic_columns = [&](const Eigen::MatrixXd& full) {
    Eigen::MatrixXd out(full.rows(), static_cast<Eigen::Index>(dyn.size()));
    for (std::size_t i = 0; i < dyn.size(); ++i)
      out.col(static_cast<Eigen::Index>(i)) = full.col(dyn[i]);
    return out;
  };
  for (int iteration = 0; iteration < 50; ++iteration) {
    active_constraint_rows(system, q, qd, gap, rate, J);
    if (gap.size() == 0 || gap.cwiseAbs().maxCoeff() < 1e-13) break;
    // least-change step: dq = -J^+ gap on the dynamic coordinates
    const Eigen::VectorXd step = dynamic_columns(J).completeOrthogonalDecomposition().solve(-gap);
    for (std::size_t i = 0; i < dyn.size(); ++i) q[dyn[i]] += step[static_cast<Eigen::Index>(i)];
    check_input(iteration < 49, "initial.project", "true",
                "the initial coordinates could not be moved onto the contacts (no convergence)");
  }
  active_constraint_rows(system, q, qd, gap, rate, J);
  if (rate.size() > 0) {
    const Eigen::VectorXd step = dynamic_columns(J).completeOrthogonalDecomposition().solve(-rate);
    for (std::size_t i = 0; i < dyn.size(); ++i) qd[dyn[i]] += step[static_cast<Eigen::Index>(i)];
  }
}

}  // namespace sepdyn
