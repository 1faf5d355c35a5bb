#pragma once
/// \file
/// What a contact mode means physically, checked on one evaluation of Eq. 8: the one place that
/// says whether a set of modes is consistent (complementarity and Coulomb's law).
///
/// - stuck: pushing (lambda_n >= 0), inside the friction cone (|lambda_t| <= mu_s lambda_n), not
///   moving along or off the surface;
/// - sliding: pushing, not moving off the surface, and its kinetic friction opposing the slip:
///   a moving contact slides the way it moves; one at zero slip speed accelerates along its slip
///   direction (strictly: else it would stay or turn back, and its friction would do work);
/// - separated: a gap that is open, opening, or closed at rest with a non-negative normal
///   acceleration (it does not fall into the surface).
/// - a touching wheel with rolling resistance, as Coulomb on its rotation: held (roll 0), not
///   turning against the surface and needing at most c_rr R lambda_n; rolling (roll +-1),
///   turning that way, or at zero rate accelerating that way.
/// A contact past an end of its finite surface can only be separated.

#include <string>
#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"

namespace sepdyn {

/// The tolerances of every contact-mode decision, scaled to the system (one struct, so that the
/// event policy names each bound instead of writing it inline). An event is located to about
/// 1e-10 s; the forces and accelerations compared at a switch are continuous there only to
/// about that order, so each bound is a few orders above what that leaves.
struct ContactTolerances {
  double force = 1e-7;         ///< N: a normal force below -force is a pull
  double velocity = 1e-8;      ///< m/s: a slip speed below this is zero
  double acceleration = 1e-5;  ///< m/s^2: a gap acceleration below -acceleration is a fall
  double gap = 1e-9;           ///< m: a gap below this is closed
  /// m/s: an active contact moving off (or into) the surface faster than this is inconsistent
  double active_gap_rate = 1e-5;
  /// N: a slip onset whose normal force is below this is an unloading contact: it leaves
  double unloaded_force = 1e-6;
  /// m, N: another contact this close to touching (or to unloading) lands (or leaves) together
  /// with the one that triggered; a symmetric landing finds one root a few 1e-10 s before the
  /// other, and its twin's root may lie 1e-14 s later, past what root finding can see
  double simultaneous_gap = 1e-8, simultaneous_force = 1e-6;
  /// m/s: a touchdown closing slower than this is grazing: no impact
  double grazing_speed = 1e-5;
  /// m/s: a sliding contact's stick event fires when its slip velocity has turned this far
  /// against its slip direction, not at zero: a contact that starts sliding at zero slip speed
  /// and turns back (its event function would start at zero and only fall, a crossing root
  /// finding cannot see) is caught, and the reversal is an event
  double reversal_speed = 1e-7;

  /// The bounds for a body of `mass` (kg) under `gravity` (m/s^2): forces scale with the weight
  /// (at least 1 N), accelerations with gravity (at least 1 m/s^2).
  static ContactTolerances for_body(double mass, double gravity);
};

/// Why a mode set is inconsistent.
enum class ModeFault {
  None,
  Pulling,              ///< an active contact's normal force pulls
  OutsideCone,          ///< a stuck contact's shear exceeds mu_s times its normal force
  MovingOnSurface,      ///< a stuck contact moves along the surface
  MovingOffSurface,     ///< an active contact moves off or into the surface
  BeyondSurface,        ///< an active contact is past an end of its surface
  FrictionAlongSlip,    ///< a sliding contact moves against its slip direction
  SlipNotStarting,      ///< a sliding contact at zero slip speed does not accelerate along it
  FallingIntoSurface,   ///< a separated contact at zero gap closes or accelerates into it
  TurningWhileHeld,     ///< a wheel held by its rolling resistance turns against the surface
  OutsideRollingBound,  ///< a held wheel needs a moment beyond c_rr R lambda_n
  TurningAgainstRoll,   ///< a rolling wheel turns against its roll direction
  RollNotStarting,  ///< a rolling wheel at zero rate does not accelerate along its roll direction
};
const char* to_string(ModeFault fault);

/// The verdict of check_modes: the first inconsistent contact and why (fault None: consistent).
struct ModeVerdict {
  ModeFault fault = ModeFault::None;
  std::size_t contact = 0;
  explicit operator bool() const { return fault == ModeFault::None; }
};

/// Whether the contact point is past an end of its (finite) surface, or at an end and moving
/// off it.
bool beyond_surface(const Contact& contact,
                    const ContactKinematics& k,
                    const ContactTolerances& tol);

/// Acceleration of contact c's gap along axis (0 tangent, 1 normal) in the evaluation `data`
/// holds.
double gap_acceleration(const ConstrainedData& data, std::size_t c, int axis);

/// Checks `modes` against the evaluation of Eq. 8 made with them (constrained_dynamics on `data`).
/// Bilateral contacts are always consistent. `lateral` (one per contact, or nullptr): loads
/// normal to the plane that a stuck contact's cone holds besides its in-plane shear.
ModeVerdict check_modes(const std::vector<Contact>& contacts,
                        const ModeSet& modes,
                        const ConstrainedData& data,
                        const ContactTolerances& tol,
                        const double* lateral = nullptr);

/// "foot2 stuck, foot3 sliding+" for messages.
std::string describe_modes(const std::vector<Contact>& contacts, const ModeSet& modes);

/// The modes a contact could take at this evaluation: every one if it touches its surface
/// (stuck, sliding either way, separated), separated alone if its gap is open or it is past an
/// end, and its current one if it is bilateral. A touching wheel with rolling resistance may be
/// held or roll either way in each.
/// One mode a contact could take: its mode, slip direction and roll (ModeSet's).
struct ModeOption {
  ContactMode mode = ContactMode::Stuck;
  int slip = 0, roll = 0;
};

std::vector<ModeOption> possible_modes(const Contact& contact,
                                       ContactMode current,
                                       int current_slip,
                                       const ContactKinematics& k,
                                       const ContactTolerances& tol);

}  // namespace sepdyn
