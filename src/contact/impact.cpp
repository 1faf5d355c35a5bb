#include "sepdyn/contact/impact.hpp"

#include <cmath>

#include <Eigen/LU>

namespace sepdyn {

ImpactResult plastic_impact(const std::vector<Contact>& contacts,
                            const ModeSet& modes,
                            const ConstrainedData& data) {
  const auto nd = static_cast<Eigen::Index>(data.dynamic.size());
  const Eigen::MatrixXd M = data.mass_dd.topLeftCorner(nd, nd);
  const Eigen::MatrixXd J = data.jacobian.topRows(data.num_rows),
                        W = data.force_directions.topRows(data.num_rows);
  Eigen::VectorXd row_velocity(data.num_rows);
  int r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Separated) continue;
    for (int axis = m == ContactMode::Stuck ? 0 : 1; axis < 2; ++axis) {
      row_velocity[r++] = data.contacts[c].gap_rate[axis];
    }
  }
  ImpactResult result;
  result.impulse.assign(contacts.size(), Vector2::Zero());
  const Eigen::MatrixXd minv_wt = M.llt().solve(W.transpose());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J * minv_wt);
  if (!(std::abs(lu.determinant()) > 1e-300)) {
    result.singular = true;
    result.velocity_change = Eigen::VectorXd::Zero(nd);
    return result;
  }
  const Eigen::VectorXd impulse = -lu.solve(row_velocity);
  result.velocity_change = minv_wt * impulse;
  r = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Stuck) {
      result.impulse[c] = Vector2(impulse[r], impulse[r + 1]);
      r += 2;
    } else if (m == ContactMode::Sliding) {
      const double n = impulse[r++];
      result.impulse[c] = Vector2(-contacts[c].spec.friction_kinetic * modes.slip[c] * n, n);
    }
  }
  return result;
}

double impact_dissipation(const ConstrainedData& data, const Eigen::VectorXd& velocity_change) {
  const auto nd = static_cast<Eigen::Index>(data.dynamic.size());
  return 0.5 * velocity_change.dot(data.mass_dd.topLeftCorner(nd, nd) * velocity_change);
}

}  // namespace sepdyn
