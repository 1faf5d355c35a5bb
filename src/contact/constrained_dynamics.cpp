#include "sepdyn/contact/constrained_dynamics.hpp"

#include <optional>

#include "schur_solve.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/dynamics.hpp"

namespace sepdyn {

ConstrainedData::ConstrainedData(const Model& model, std::size_t num_contacts) {
  const int n = model.num_coordinates();
  for (int k = 0; k < n; ++k) {
    const Coordinate& c = model.coordinates()[k];
    const bool is_prescribed =
        c.base >= 0 && model.base_coordinates()[c.base].spec.mode == BaseMode::Prescribed;
    (is_prescribed ? prescribed : dynamic).push_back(k);
  }
  const int nd = static_cast<int>(dynamic.size());
  dynamic_first = true;
  for (int i = 0; i < nd; ++i) dynamic_first = dynamic_first && dynamic[i] == i;
  SEPDYN_DEMAND(static_cast<int>(2 * num_contacts) <= kMaxConstraints);
  contacts.resize(num_contacts);
  for (auto& c : contacts) {
    c.jacobian = Matrix2N::Zero(2, n);
  }
  mass_dd = MatrixN::Zero(nd, nd);
  free_force = VectorN::Zero(nd);
  free_acceleration = VectorN::Zero(nd);
  qdd = VectorN::Zero(n);
  contact_force.assign(num_contacts, Vector2::Zero());
  rolling_moment.assign(num_contacts, 0.0);
}

void assemble_constrained_system(const std::vector<Contact>& contacts,
                                 const ModeSet& modes,
                                 const Data& data,
                                 const VectorN& tau,
                                 const VectorN& qdd_prescribed,
                                 double baumgarte,
                                 ConstrainedData& out) {
  const MatrixN& M = data.mass_matrix;
  const VectorN& h = data.bias;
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
  // active constraint rows: stuck (tangent, normal), sliding (normal, force along J_n - mu s J_t);
  // a wheel held from turning adds its rotation's row, one turning against its rolling
  // resistance moves its normal force's direction by -c_rr R s J_roll
  int rows = 0;
  out.symmetric = true;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Separated) continue;
    rows += m == ContactMode::Stuck ? 2 : 1;
    if (m == ContactMode::Sliding) out.symmetric = false;
    if (contacts[c].resists_rolling()) {
      if (modes.roll[c] == 0) ++rows;
      if (modes.roll[c] != 0) out.symmetric = false;
    }
  }
  out.num_rows = rows;
  out.jacobian.resize(rows, nd);
  out.force_directions.resize(rows, nd);
  out.rhs.resize(rows);
  const double a = baumgarte;
  int r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Separated) continue;
    const ContactKinematics& ck = out.contacts[c];
    const double mu_slip = contacts[c].spec.friction_kinetic * modes.slip[c];
    const Vector2 bias = stabilised_bias(ck, modes.anchor[c], a);
    const int normal_row = r + (m == ContactMode::Stuck ? 1 : 0);
    for (int axis = m == ContactMode::Stuck ? 0 : 1; axis < 2; ++axis, ++r) {
      out.row_axis[static_cast<std::size_t>(r)] = static_cast<signed char>(axis);
      out.row_normal[static_cast<std::size_t>(r)] = normal_row;
      out.row_scale[static_cast<std::size_t>(r)] = 1.0;
      for (int i = 0; i < nd; ++i) {
        out.jacobian(r, i) = ck.jacobian(axis, d[i]);
        out.force_directions(r, i) = m == ContactMode::Sliding
                                         ? ck.jacobian(1, d[i]) - mu_slip * ck.jacobian(0, d[i])
                                         : ck.jacobian(axis, d[i]);
      }
      double rhs = bias[axis];
      for (int k : p) rhs += ck.jacobian(axis, k) * qdd_prescribed[k];
      out.rhs[r] = rhs;
    }
    if (!contacts[c].resists_rolling()) continue;
    const VectorN& roll = contacts[c].roll_jacobian;
    if (modes.roll[c] == 0) {
      // held: the rotation's acceleration vanishes, its rate drift damped at the Baumgarte rate
      out.row_axis[static_cast<std::size_t>(r)] = 2;
      out.row_normal[static_cast<std::size_t>(r)] = normal_row;
      out.row_scale[static_cast<std::size_t>(r)] =
          contacts[c].rolling_bound(1.0) * contacts[c].spec.radius;
      double rhs = 2.0 * a * ck.roll_rate;
      for (int i = 0; i < nd; ++i) out.jacobian(r, i) = out.force_directions(r, i) = roll[d[i]];
      for (int k : p) rhs += roll[k] * qdd_prescribed[k];
      out.rhs[r++] = rhs;
    } else {
      const double lever = contacts[c].rolling_bound(1.0) * modes.roll[c];
      for (int i = 0; i < nd; ++i) out.force_directions(normal_row, i) -= lever * roll[d[i]];
    }
  }
  out.assembled = true;
}

SolveStatus constrained_dynamics(const Model& model,
                                 Data& data,
                                 const std::vector<Contact>& contacts,
                                 const ModeSet& modes,
                                 const VectorN& tau,
                                 const VectorN& qdd_prescribed,
                                 double baumgarte,
                                 ConstrainedData& out) {
  const MatrixN& M = mass_matrix(model, data);
  const VectorN& h = bias_forces(model, data);
  out.assembled = false;
  const auto& d = out.dynamic;
  const int nd = static_cast<int>(d.size());

  // every contact's kinematics, whatever its mode (the mode logic reads them all)
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    out.contact_force[c].setZero();
    contact_kinematics(model, data, contacts[c], out.contacts[c]);
  }

  // every contact stuck, small sizes: assembled and solved on compile-time sizes; otherwise
  // the general assembly and schur_solve
  // (a wheel's rolling resistance is not in the fast path's rows)
  bool all_stuck = true;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    all_stuck = all_stuck && modes.mode[c] == ContactMode::Stuck && !contacts[c].resists_rolling();
  }
  std::optional<SolveStatus> solved;
  if (all_stuck) {
    solved = assemble_and_solve_stuck({&M, &h, &tau, &qdd_prescribed, &modes, baumgarte}, out);
    // redundant rows (a box flat on two stuck corners): the general path's least-norm solve
    if (solved == SolveStatus::ConstraintsSingular) solved.reset();
  }
  if (!solved) {
    assemble_constrained_system(contacts, modes, data, tau, qdd_prescribed, baumgarte, out);
    solved = schur_solve(out);
  }
  if (*solved != SolveStatus::Ok) return *solved;
  int r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ContactMode m = modes.mode[c];
    out.rolling_moment[c] = 0.0;
    if (m == ContactMode::Stuck) {
      out.contact_force[c] = Vector2(out.lambda[r], out.lambda[r + 1]);
      r += 2;
    } else if (m == ContactMode::Sliding) {
      const double normal = out.lambda[r++];
      out.contact_force[c] =
          Vector2(-contacts[c].spec.friction_kinetic * modes.slip[c] * normal, normal);
    }
    if (m == ContactMode::Separated || !contacts[c].resists_rolling()) continue;
    out.rolling_moment[c] =
        modes.roll[c] == 0 ? out.lambda[r++]
                           : -contacts[c].rolling_bound(out.contact_force[c][1]) * modes.roll[c];
  }
  out.qdd = qdd_prescribed;
  for (int i = 0; i < nd; ++i) out.qdd[d[i]] = out.free_acceleration[i];
  return SolveStatus::Ok;
}

}  // namespace sepdyn
