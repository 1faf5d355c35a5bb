#pragma once
/// \file
/// The plastic impact map: the impulse that stops every active contact row at once.

#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"
#include "sepdyn/contact/mode_checks.hpp"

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

namespace sepdyn {

/// What a contact does in an impact.
enum class ImpactRole {
  Apart,    ///< not touching: takes no impulse
  Landing,  ///< touching down: Newton's restitution e applies to its normal velocity
  Active,   ///< already held (stuck or sliding): its rows end at rest
};

/// A consistent impact of several contacts at once, found among every combination of what
/// each touching contact does (stuck: both rows stop; sliding: the normal row stops, the
/// impulse on the cone's edge against the slip; leaving: no impulse), fewest changes from the
/// proposal (landing contacts stuck, active ones as they are) first. Consistent: every impulse
/// pushes; a stuck one lies in the friction cone (mu_s); a sliding one still slides the way its
/// friction opposes (no reversal during the impact); a leaving one does not move into the
/// surface; and the impact dissipates energy (E after minus E before, less the prescribed
/// drives' impulsive work, is <= 0). A landing contact's normal row ends at -e times its
/// arriving normal velocity (e its restitution; 0: plastic).
struct SimultaneousImpact {
  bool found = false;
  ModeSet modes;                    ///< what each contact does after it
  Eigen::VectorXd velocity_change;  ///< of the dynamic coordinates
  std::vector<Vector2> impulse;     ///< [shear, normal] per contact, N s
  double dissipated = 0.0;          ///< J, >= 0
  double drive_work = 0.0;          ///< the prescribed drives' impulsive work, J
};

/// `data` holds an evaluation at the impact's instant (the contacts' kinematics, mass_dd from
/// an assembly, and the dynamic coordinates' indices); `mass` and `qd` are the full M and rates.
SimultaneousImpact solve_simultaneous_impact(const std::vector<Contact>& contacts,
                                             const std::vector<ImpactRole>& roles,
                                             const ModeSet& current,
                                             const ConstrainedData& data,
                                             const MatrixN& mass,
                                             const VectorN& qd,
                                             const ContactTolerances& tol);

}  // namespace sepdyn
