#pragma once
/// \file
/// The impact map: the impulses of every contact that touches, at once.

#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"
#include "sepdyn/contact/mode_checks.hpp"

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
