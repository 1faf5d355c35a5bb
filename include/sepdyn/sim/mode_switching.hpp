#pragma once
/// \file
/// What happens at a contact event (the event policy): the impact map at touchdown and the
/// choice of a consistent set of contact modes, at events and at the start.
///
/// Complementarity: every stuck contact has lambda_n >= 0 and |lambda_t| <= mu_s lambda_n; every
/// sliding one lambda_n >= 0 and, when its slip speed is zero, a tangential acceleration along its
/// slip direction; every separated one a gap >= 0 that is opening, or closing no faster than
/// zero acceleration allows. The mode the event suggests is tried first; if it is inconsistent,
/// every combination is tried, fewest changes first. None consistent (Painleve's paradox, or a
/// body that can neither stick, slide nor leave) is an error.

#include <string>
#include <vector>

#include "sepdyn/contact/mode_checks.hpp"
#include "sepdyn/sim/system.hpp"

namespace sepdyn {

/// One contact event, as recorded in summary.json.
struct ContactEvent {
  double time = 0.0;    ///< s
  std::string contact;  ///< the contact's name
  /// What happened: the trigger where it says so, else the mode change itself (a slip onset
  /// that ends in a lift-off is recorded as the lift-off)
  EventKind kind = EventKind::None;
  ContactMode from = ContactMode::Stuck, to = ContactMode::Stuck;
  int slip_from = 0, slip_to = 0;     ///< slip directions (sliding only)
  int roll_from = 0, roll_to = 0;     ///< a wheel's roll (ModeSet::roll) before and after
  Vector2 force = Vector2::Zero();    ///< [shear, normal] just before, N
  Vector2 impulse = Vector2::Zero();  ///< [shear, normal] of a touchdown's impact, N s
  double energy_lost = 0.0;           ///< kinetic energy lost in the impact, J
  bool at_start = false;              ///< the initial modes were inconsistent and changed
  std::string note;                   ///< why, or the other consistent mode sets (or empty)
};

/// The outcome of the search for consistent modes.
struct ModeChoice {
  bool found = false;
  ModeSet modes;                      ///< the consistent set nearest the proposal
  std::vector<ModeSet> alternatives;  ///< other sets as near and as consistent
};

/// Applies the events found at (t, x): touchdowns get the plastic impact map (x's velocities
/// change), then ws.modes becomes a consistent mode set. Returns a record per contact whose mode
/// or velocity changed. Throws SimulationError when no mode set is consistent.
std::vector<ContactEvent> switch_modes(const System& system,
                                       Workspace& ws,
                                       double t,
                                       Eigen::VectorXd& x,
                                       const std::vector<int>& found);

/// Checks ws.modes at the start (t, x) and, if they are inconsistent (a stuck foot that would
/// pull, a shear outside the cone), sets the consistent modes nearest them. Returns a record
/// (at_start) per contact that changed. Throws InputError, naming the contact and its fault,
/// when no mode set is consistent.
std::vector<ContactEvent> resolve_initial_modes(const System& system,
                                                Workspace& ws,
                                                double t,
                                                const Eigen::VectorXd& x);

/// Whether `modes` is consistent at (t, x) (contact/mode_checks.hpp); evaluates into ws.
bool modes_consistent(
    const System& system, Workspace& ws, double t, const Eigen::VectorXd& x, const ModeSet& modes);

/// The proposal if it is consistent at (t, x), else every combination of the modes each
/// contact can take, fewest changes first; evaluates into ws (ws.modes is left changed).
ModeChoice choose_consistent_modes(const System& system,
                                   Workspace& ws,
                                   double t,
                                   const Eigen::VectorXd& x,
                                   const ModeSet& proposed);

/// The event a mode change is: lift-off (to separated), touchdown (from separated), slip onset
/// (stuck to sliding), stick (sliding to stuck), slip reversal (sliding, direction turned), or
/// None (no change).
EventKind transition_kind(ContactMode from, int slip_from, ContactMode to, int slip_to);

/// What to call a contact's event: touchdown (an impulse that lands it), impact (an impulse
/// that held nothing, or left its mode), off-edge (a lift-off at a surface's end), else the
/// mode change (transition_kind).
EventKind name_event(
    EventKind trigger, ContactMode from, int slip_from, ContactMode to, int slip_to, bool impacted);

/// A record per contact whose mode changed or that took an impulse.
std::vector<ContactEvent> make_event_records(const System& system,
                                             double t,
                                             const ModeSet& before,
                                             const ModeChoice& choice,
                                             const std::vector<EventKind>& trigger,
                                             const std::vector<Vector2>& force_before,
                                             const std::vector<Vector2>& impulse,
                                             double dissipated);

}  // namespace sepdyn
