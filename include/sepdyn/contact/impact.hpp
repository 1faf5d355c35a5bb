#pragma once
/// \file
/// The plastic impact map: the impulse that stops every active contact row at once.

#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"

namespace sepdyn {

/// The result of an impact: the dynamic coordinates' velocity change and each contact's impulse.
struct ImpactResult {
  Eigen::VectorXd velocity_change;  ///< dqd of the dynamic coordinates (dim nd)
  std::vector<Vector2> impulse;     ///< [shear, normal] of the base on the body, N s
  bool singular = false;            ///< J M^-1 W^T was singular: no impulse could be found
};

/// Solves J (qd + M^-1 W^T Lambda) = 0 for the active rows of `modes` (stuck: both rows; sliding:
/// the normal row, acting along W = J_n - mu_k s J_t) on the system `data` holds assembled
/// (ConstrainedData::assembled, at the rows' velocities data.contacts[c].gap_rate). Prescribed
/// coordinates are infinitely massive: the impulse changes the dynamic coordinates only, and
/// the rows' velocities keep the prescribed coordinates' share.
ImpactResult plastic_impact(const std::vector<Contact>& contacts,
                            const ModeSet& modes,
                            const ConstrainedData& data);

/// Energy an impact dissipates (Kelvin): 1/2 dv' M_dd dv over the dynamic coordinates, J. With a
/// still base it is the kinetic energy lost.
double impact_dissipation(const ConstrainedData& data, const Eigen::VectorXd& velocity_change);

}  // namespace sepdyn
