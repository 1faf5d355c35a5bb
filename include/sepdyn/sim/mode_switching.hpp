#pragma once
/// \file
/// What happens at a contact event: the impact map at touchdown and the choice of a consistent
/// set of contact modes.
///
/// Complementarity: every stuck contact has lambda_n >= 0 and |lambda_t| <= mu_s lambda_n; every
/// sliding one lambda_n >= 0 and, when its slip speed is zero, a tangential acceleration along its
/// slip direction; every separated one a gap >= 0 that is opening, or closing no faster than
/// zero acceleration allows. The mode the event suggests is tried first; if it is inconsistent,
/// every combination is tried, fewest changes first. None consistent (Painleve's paradox, or a
/// body that can neither stick, slide nor leave) is an error.

#include <string>
#include <vector>

#include "sepdyn/sim/system.hpp"

namespace sepdyn {

/// One contact event, as recorded in summary.json.
struct ContactEvent {
  double time = 0.0;                 ///< s
  std::string contact;               ///< the contact's name
  EventKind kind = EventKind::None;  ///< what triggered it
  ContactMode from = ContactMode::Stuck, to = ContactMode::Stuck;
  Vector2 force = Vector2::Zero();    ///< [shear, normal] just before, N
  Vector2 impulse = Vector2::Zero();  ///< [shear, normal] of a touchdown's impact, N s
  double energy_lost = 0.0;           ///< kinetic energy lost in the impact, J
};

/// Applies the events found at (t, x): touchdowns get the plastic impact map (x's velocities
/// change), then ws.modes becomes a consistent mode set. Returns a record per contact whose mode
/// or velocity changed. Throws SimulationError when no mode set is consistent.
std::vector<ContactEvent> switch_modes(const System& system,
                                       Workspace& ws,
                                       double t,
                                       Eigen::VectorXd& x,
                                       const std::vector<int>& found);

/// Whether `modes` is consistent at (t, x) (see the file comment); evaluates into ws.
bool modes_consistent(
    const System& system, Workspace& ws, double t, const Eigen::VectorXd& x, const ModeSet& modes);

/// Plastic impact at (t, x) with the contacts of `modes` active: the impulse Lambda that makes
/// every active row's velocity zero, J (qd + M^-1 W^T Lambda) = 0. Writes the new velocities
/// into x and returns the impulses per contact ([shear, normal], N s). Throws SimulationError if
/// the impact problem is singular.
std::vector<Vector2> plastic_impact(
    const System& system, Workspace& ws, double t, Eigen::VectorXd& x, const ModeSet& modes);

}  // namespace sepdyn
