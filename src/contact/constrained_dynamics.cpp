#include "sepdyn/contact/constrained_dynamics.hpp"

#include "schur_solve.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/dynamics.hpp"

namespace sepdyn {

ConstrainedData::ConstrainedData(const Model& model, std::size_t num_contacts) {
  const int n = model.num_coordinates();
  for (int k = 0; k < n; ++k) {
    const Coordinate& c = model.coordinates()[k];
    const bool is_prescribed =
        c.is_base && model.base_coordinates()[c.base].spec.mode == BaseMode::Prescribed;
    (is_prescribed ? prescribed : dynamic).push_back(k);
  }
  const int nd = static_cast<int>(dynamic.size());
  SEPDYN_DEMAND(static_cast<int>(2 * num_contacts) <= kMaxConstraints);
  contacts.resize(num_contacts);
  for (auto& c : contacts) {
    c.jacobian = Matrix2N::Zero(2, n);
    c.point.jacobian = Matrix2N::Zero(2, n);
  }
  mass_dd = MatrixN::Zero(nd, nd);
  free_force = VectorN::Zero(nd);
  free_acceleration = VectorN::Zero(nd);
  qdd = VectorN::Zero(n);
  contact_force.assign(num_contacts, Vector2::Zero());
}

SolveStatus constrained_dynamics(const Model& model,
                                 Data& data,
                                 const std::vector<Contact>& contacts,
                                 const std::vector<ContactMode>& modes,
                                 const VectorN& tau,
                                 const VectorN& qdd_prescribed,
                                 double baumgarte,
                                 ConstrainedData& out) {
  const MatrixN& M = mass_matrix(model, data);
  const VectorN& h = bias_forces(model, data);
  const auto& d = out.dynamic;
  const auto& p = out.prescribed;
  const int nd = static_cast<int>(d.size());

  // f_d = tau_d - h_d - M_dp betadd; M_dd
  out.free_force.resize(nd);
  out.mass_dd.resize(nd, nd);
  for (int i = 0; i < nd; ++i) {
    double f = tau[d[i]] - h[d[i]];
    for (int k : p) f -= M(d[i], k) * qdd_prescribed[k];
    out.free_force[i] = f;
    for (int j = 0; j < nd; ++j) out.mass_dd(i, j) = M(d[i], d[j]);
  }

  // active constraint rows
  int rows = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    out.contact_force[c].setZero();
    contact_kinematics(model, data, contacts[c], out.contacts[c]);
    if (modes[c] != ContactMode::Separated) rows += modes[c] == ContactMode::Stuck ? 2 : 1;
  }
  out.num_rows = rows;
  out.jacobian.resize(rows, nd);
  out.rhs.resize(rows);
  const double a = baumgarte;
  int r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (modes[c] == ContactMode::Separated) continue;
    SEPDYN_DEMAND(modes[c] == ContactMode::Stuck);  // sliding arrives with unilateral contacts
    const ContactKinematics& ck = out.contacts[c];
    for (int axis = 0; axis < 2; ++axis, ++r) {
      for (int i = 0; i < nd; ++i) out.jacobian(r, i) = ck.jacobian(axis, d[i]);
      double rhs = ck.bias[axis] + 2.0 * a * ck.gap_rate[axis] + a * a * ck.gap[axis];
      for (int k : p) rhs += ck.jacobian(axis, k) * qdd_prescribed[k];
      out.rhs[r] = rhs;
    }
  }

  const SolveStatus status = schur_solve(out);
  if (status != SolveStatus::Ok) return status;
  r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (modes[c] == ContactMode::Separated) continue;
    out.contact_force[c] = Vector2(out.lambda[r], out.lambda[r + 1]);
    r += 2;
  }
  out.qdd = qdd_prescribed;
  for (int i = 0; i < nd; ++i) out.qdd[d[i]] = out.free_acceleration[i];
  return SolveStatus::Ok;
}

}  // namespace sepdyn
