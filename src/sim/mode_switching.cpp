// The event policy: what an event proposes, which contacts join it, when an impact happens, and
// the search for consistent modes. What a mode means, and whether a set is consistent, is
// contact/'s (mode_checks.hpp); the impulse solve too (impact.hpp).

#include "sepdyn/sim/mode_switching.hpp"

#include <algorithm>
#include <cmath>

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/impact.hpp"

namespace sepdyn {
namespace {

std::string at_time(double t) {
  return "at t = " + std::to_string(t) + " s: ";
}

void evaluate(const System& system, Workspace& ws, double t, const Eigen::VectorXd& x) {
  Eigen::VectorXd xdot(x.size());
  if (!system.derivative(t, x.data(), xdot.data(), ws)) {
    throw SimulationError(
        at_time(t) + "the dynamics cannot be evaluated while choosing contact modes", t);
  }
}

// ws's last evaluation with its assembled system of Eq. 8 (M_dd, J, W) stored
void evaluate_assembled(const System& system, Workspace& ws, double t, const Eigen::VectorXd& x) {
  evaluate(system, ws, t, x);
  if (ws.constrained.assembled) return;
  assemble_constrained_system(system.contacts(), ws.modes, ws.data, system.applied_forces(ws),
                              ws.qdd_prescribed, system.options().baumgarte, ws.constrained);
}

std::string describe_trigger(const System& system, const std::vector<EventKind>& trigger) {
  std::string out;
  for (std::size_t c = 0; c < trigger.size(); ++c) {
    if (trigger[c] == EventKind::None) continue;
    out += (out.empty() ? "" : ", ") + std::string(to_string(trigger[c])) + " of " +
           system.contacts()[c].spec.name;
  }
  return out.empty() ? "none" : out;
}

void set_mode(ModeSet& m, std::size_t c, ContactMode mode, int slip = 0) {
  m.mode[c] = mode;
  m.slip[c] = slip;
  if (mode == ContactMode::Separated) m.roll[c] = 0;  // a wheel lands held; the search decides
}

// a contact that lands or stops slipping: stuck, but a frictionless one (a joint's stop) cannot
// stick, whose tangential row would be redundant with its joint: it slides
void set_held(const System& system, ModeSet& m, std::size_t c) {
  if (system.contacts()[c].frictionless()) {
    set_mode(m, c, ContactMode::Sliding, m.slip[c] != 0 ? m.slip[c] : 1);
  } else {
    set_mode(m, c, ContactMode::Stuck);
  }
}

// Step 1: the mode each event proposes for its contact
void propose_from_events(const System& system,
                         double t,
                         const ModeSet& before,
                         const std::vector<Vector2>& force_before,
                         const double* lateral_before,
                         const std::vector<int>& found,
                         std::vector<EventKind>& trigger,
                         ModeSet& proposed) {
  const ContactTolerances& tol = system.tolerances();
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i] == 0) continue;
    const std::size_t c = i / kEventsPerContact;
    const EventKind kind = system.event_kind(before, static_cast<int>(i));
    trigger[c] = kind;
    switch (kind) {
      case EventKind::LiftOff:
      case EventKind::OffEdge:  // off the end of the surface: nothing holds it any more
        set_mode(proposed, c, ContactMode::Separated);
        break;
      case EventKind::SlipOnset:
        if (force_before[c][1] < tol.unloaded_force) {
          // the cone closes on a vanishing normal force: the contact is unloading, and leaves
          set_mode(proposed, c, ContactMode::Separated);
          trigger[c] = EventKind::LiftOff;
          break;
        }
        if (lateral_before && std::abs(lateral_before[c]) > tol.force) {
          // the resultant of the in-plane shear and the lateral load reached the cone: the
          // foot slips partly out of the plane, which the planar model cannot follow
          throw SimulationError(
              at_time(t) + "the friction cone of " + system.contacts()[c].spec.name +
                  " is reached by the resultant of its in-plane shear (" +
                  std::to_string(force_before[c][0]) + " N) and its lateral load (" +
                  std::to_string(lateral_before[c]) + " N) at a normal force of " +
                  std::to_string(force_before[c][1]) +
                  " N: it would slip out of the plane, which a planar model cannot follow "
                  "(friction_check: in-plane holds the in-plane shear alone)",
              t);
        }
        // the cone's edge reached: lambda_t = +mu lambda_n (slot 1) holds the body against
        // sliding towards -t
        set_mode(proposed, c, ContactMode::Sliding, (i % kEventsPerContact == 1) ? -1 : 1);
        break;
      case EventKind::Stick:
      case EventKind::Touchdown:
        set_held(system, proposed, c);
        break;
      case EventKind::RollOnset:
        // the moment reached +bound (slot 3): it turns back, or -bound (slot 4): forward; on a
        // vanishing normal force the wheel is unloading, and its lift-off says so
        if (force_before[c][1] >= tol.unloaded_force)
          proposed.roll[c] = (i % kEventsPerContact == 3) ? -1 : 1;
        break;
      case EventKind::RollStop:
        proposed.roll[c] = 0;
        break;
      case EventKind::None:
      case EventKind::SlipReversal:
      case EventKind::Impact:
        break;
    }
  }
}

bool triggered(const std::vector<EventKind>& trigger, EventKind kind) {
  return std::find(trigger.begin(), trigger.end(), kind) != trigger.end();
}

// Step 2: contacts within a hair of the same event join it. A symmetric landing finds one root a
// few 1e-10 s before the other; a contact unloaded to within a hair of zero may have its own root
// 1e-14 s later, and once its force starts at or below zero the root finding cannot see it cross.
// If such a contact must stay (its gap would close), the mode search finds the proposal
// inconsistent and keeps it.
void join_simultaneous(const System& system,
                       const ModeSet& before,
                       const std::vector<Vector2>& force_before,
                       const ConstrainedData& cd,
                       std::vector<EventKind>& trigger,
                       ModeSet& proposed) {
  const auto& contacts = system.contacts();
  const ContactTolerances& tol = system.tolerances();
  const bool touchdown = triggered(trigger, EventKind::Touchdown);
  const bool lift_off = triggered(trigger, EventKind::LiftOff);
  const bool slip = triggered(trigger, EventKind::SlipOnset);
  const bool roll = triggered(trigger, EventKind::RollOnset);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!contacts[c].spec.unilateral || trigger[c] != EventKind::None) continue;
    const ContactKinematics& k = cd.contacts[c];
    if (touchdown && before.mode[c] == ContactMode::Separated && k.gap[1] < tol.simultaneous_gap &&
        k.gap_rate[1] < 0.0 && !beyond_surface(contacts[c], k, tol)) {
      trigger[c] = EventKind::Touchdown;
      set_held(system, proposed, c);
    } else if (lift_off && before.mode[c] != ContactMode::Separated &&
               force_before[c][1] < tol.simultaneous_force) {
      trigger[c] = EventKind::LiftOff;
      set_mode(proposed, c, ContactMode::Separated);
    } else if (slip && before.mode[c] == ContactMode::Stuck &&
               force_before[c][1] >= tol.unloaded_force &&
               std::abs(force_before[c][0]) >
                   contacts[c].spec.friction_static * force_before[c][1] -
                       tol.simultaneous_force * std::max(1.0, force_before[c][1])) {
      // a box's corners, whose shears follow their normal forces, reach their cones together:
      // the box slides as a whole, each corner the way its shear pushes it
      trigger[c] = EventKind::SlipOnset;
      set_mode(proposed, c, ContactMode::Sliding, force_before[c][0] > 0.0 ? -1 : 1);
    }
    // the wheels of one board, whose holding moments follow their normal forces, reach their
    // rolling resistance together: they start to turn together
    if (roll && contacts[c].resists_rolling() && before.mode[c] != ContactMode::Separated &&
        before.roll[c] == 0 && trigger[c] == EventKind::None &&
        force_before[c][1] >= tol.unloaded_force &&
        std::abs(cd.rolling_moment[c]) > contacts[c].rolling_bound(force_before[c][1]) -
                                             tol.simultaneous_force * contacts[c].spec.radius *
                                                 std::max(1.0, force_before[c][1])) {
      trigger[c] = EventKind::RollOnset;
      proposed.roll[c] = cd.rolling_moment[c] > 0.0 ? -1 : 1;
    }
  }
}

// Step 3: a gap closing beyond the surface's end is no touchdown (the point passes the end), and
// a grazing one (no closing speed) needs no impact: the mode search decides
void drop_false_touchdowns(const System& system,
                           const ConstrainedData& cd,
                           std::vector<EventKind>& trigger,
                           ModeSet& proposed) {
  const ContactTolerances& tol = system.tolerances();
  for (std::size_t c = 0; c < trigger.size(); ++c) {
    if (trigger[c] != EventKind::Touchdown) continue;
    const ContactKinematics& k = cd.contacts[c];
    if (beyond_surface(system.contacts()[c], k, tol) || k.gap_rate[1] > -tol.grazing_speed) {
      trigger[c] = EventKind::None;
      set_mode(proposed, c, ContactMode::Separated);
    }
  }
}

// Step 4: the impact of the touchdowns, solved together with every contact already held
// (contact/impact.hpp: restitution, Coulomb friction in the impulse, never a gain of energy).
// Changes x's velocities and the account; the proposal becomes what each contact does after it.
SimultaneousImpact apply_impact(const System& system,
                                Workspace& ws,
                                double t,
                                Eigen::VectorXd& x,
                                const ModeSet& before,
                                const std::vector<EventKind>& trigger,
                                ModeSet& proposed) {
  const auto& contacts = system.contacts();
  const std::size_t nc = contacts.size();
  std::vector<ImpactRole> roles(nc, ImpactRole::Apart);
  for (std::size_t c = 0; c < nc; ++c) {
    if (trigger[c] == EventKind::Touchdown) {
      roles[c] = ImpactRole::Landing;
    } else if (before.mode[c] != ContactMode::Separated) {
      roles[c] = ImpactRole::Active;
    }
  }
  ws.modes = before;
  evaluate_assembled(system, ws, t, x);  // the velocities the bodies arrive with, and M_dd
  const SimultaneousImpact impact =
      solve_simultaneous_impact(contacts, roles, before, ws.constrained, ws.data.mass_matrix,
                                ws.data.qd, system.tolerances());
  if (!impact.found) {
    std::string landing;
    for (std::size_t c = 0; c < nc; ++c) {
      if (roles[c] == ImpactRole::Landing)
        landing += (landing.empty() ? "" : ", ") + contacts[c].spec.name;
    }
    throw SimulationError(at_time(t) + "the touchdown of " + landing +
                              " has no consistent impact (no combination of sticking, sliding "
                              "and leaving pushes, keeps to the friction cones and dissipates)",
                          t);
  }
  for (std::size_t c = 0; c < nc; ++c) {
    if (roles[c] == ImpactRole::Apart) continue;
    proposed.mode[c] = impact.modes.mode[c];
    proposed.slip[c] = impact.modes.slip[c];
  }
  const auto nd = static_cast<Eigen::Index>(ws.constrained.dynamic.size());
  if (const int a = system.account_offset(); a >= 0) {
    // the drives' impulsive work and the impact's loss enter the account, so that the energy
    // balance holds across the jump: dE = W_drive - loss
    x[a + static_cast<int>(Account::DriveWork)] += impact.drive_work;
    x[a + static_cast<int>(Account::ImpactLoss)] += impact.dissipated;
  }
  x.segment(nd, nd) += impact.velocity_change;
  return impact;
}

}  // namespace

bool modes_consistent(
    const System& system, Workspace& ws, double t, const Eigen::VectorXd& x, const ModeSet& modes) {
  ws.modes = modes;
  Eigen::VectorXd xdot(x.size());
  if (!system.derivative(t, x.data(), xdot.data(), ws)) return false;
  return static_cast<bool>(check_modes(system.contacts(), modes, ws.constrained,
                                       system.tolerances(), system.cone_lateral(ws)));
}

ModeChoice choose_consistent_modes(const System& system,
                                   Workspace& ws,
                                   double t,
                                   const Eigen::VectorXd& x,
                                   const ModeSet& proposed) {
  const auto& contacts = system.contacts();
  const std::size_t nc = contacts.size();
  ModeChoice choice;
  ws.modes = proposed;
  // a proposal whose Eq. 8 cannot be solved (one wheel of a rigid board turning while the other
  // is held) is inconsistent: the search below looks further (the kinematics it reads are
  // computed before the solve)
  Eigen::VectorXd xdot(x.size());
  const bool solvable = system.derivative(t, x.data(), xdot.data(), ws);
  const ModeVerdict proposal = solvable ? check_modes(contacts, proposed, ws.constrained,
                                                      system.tolerances(), system.cone_lateral(ws))
                                        : ModeVerdict{ModeFault::Pulling, 0};
  if (proposal) {
    choice.modes = proposed;
    choice.found = true;
    return choice;
  }
  // every combination, fewest changes from the proposal first
  std::vector<std::vector<ModeOption>> options(nc);
  std::vector<double> tangential_gap(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    options[c] = possible_modes(contacts[c], proposed.mode[c], proposed.slip[c],
                                ws.constrained.contacts[c], system.tolerances());
    tangential_gap[c] = ws.constrained.contacts[c].gap[0];
  }
  std::vector<std::pair<int, ModeSet>> candidates;
  std::vector<std::size_t> pick(nc, 0);
  while (true) {
    ModeSet m = proposed;
    int changes = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      const ModeOption& o = options[c][pick[c]];
      set_mode(m, c, o.mode, o.slip);
      m.roll[c] = o.roll;
      if (m.mode[c] == ContactMode::Stuck && proposed.mode[c] != ContactMode::Stuck) {
        m.anchor[c] = tangential_gap[c];
      }
      changes += (m.mode[c] != proposed.mode[c] || m.slip[c] != proposed.slip[c] ||
                  m.roll[c] != proposed.roll[c])
                     ? 1
                     : 0;
    }
    if (changes > 0) candidates.emplace_back(changes, m);
    std::size_t c = 0;
    while (c < nc && ++pick[c] == options[c].size()) pick[c++] = 0;
    if (c == nc) break;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  int found_changes = -1;
  for (const auto& [changes, m] : candidates) {
    if (found_changes >= 0 && changes > found_changes) break;
    if (!modes_consistent(system, ws, t, x, m)) continue;
    if (found_changes < 0) {
      choice.modes = m;
      choice.found = true;
      found_changes = changes;
    } else {
      // as few changes and consistent too: the contact problem has several solutions
      choice.alternatives.push_back(m);
    }
  }
  return choice;
}

std::vector<ContactEvent> switch_modes(const System& system,
                                       Workspace& ws,
                                       double t,
                                       Eigen::VectorXd& x,
                                       const std::vector<int>& found) {
  const auto& contacts = system.contacts();
  const std::size_t nc = contacts.size();
  const ModeSet before = ws.modes;
  evaluate(system, ws, t, x);
  const std::vector<Vector2> force_before = ws.constrained.contact_force;
  std::vector<EventKind> trigger(nc, EventKind::None);
  ModeSet proposed = before;
  const auto lateral_copy = ws.out_of_plane.lateral;
  const double* lateral_before = system.cone_lateral(ws) ? lateral_copy.data() : nullptr;
  propose_from_events(system, t, before, force_before, lateral_before, found, trigger, proposed);
  join_simultaneous(system, before, force_before, ws.constrained, trigger, proposed);
  drop_false_touchdowns(system, ws.constrained, trigger, proposed);
  const bool impact = triggered(trigger, EventKind::Touchdown);
  SimultaneousImpact impulse;
  impulse.impulse.assign(nc, Vector2::Zero());
  if (impact) impulse = apply_impact(system, ws, t, x, before, trigger, proposed);
  // Step 5: a contact that sticks or lands is held where it is
  ws.modes = before;
  evaluate(system, ws, t, x);
  for (std::size_t c = 0; c < nc; ++c) {
    const bool newly_stuck =
        proposed.mode[c] == ContactMode::Stuck && before.mode[c] != ContactMode::Stuck;
    if (trigger[c] == EventKind::Stick || trigger[c] == EventKind::Touchdown || newly_stuck) {
      proposed.anchor[c] = ws.constrained.contacts[c].gap[0];
    }
  }
  // Step 6: the consistent modes nearest the proposal
  const ModeChoice choice = choose_consistent_modes(system, ws, t, x, proposed);
  if (!choice.found) {
    throw SimulationError(at_time(t) +
                              "no contact mode is consistent (no combination of stuck, "
                              "sliding and separated satisfies complementarity: Painleve's "
                              "paradox?); the modes were " +
                              describe_modes(contacts, before) + " and the event " +
                              describe_trigger(system, trigger),
                          t);
  }
  ws.modes = choice.modes;
  evaluate_assembled(system, ws, t, x);
  return make_event_records(system, t, before, choice, trigger, force_before, impulse.impulse,
                            impulse.dissipated);
}

std::vector<ContactEvent> resolve_initial_modes(const System& system,
                                                Workspace& ws,
                                                double t,
                                                const Eigen::VectorXd& x) {
  evaluate(system, ws, t, x);
  // a contact given as sliding slides the way its point moves at the start
  bool directed = false;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    if (ws.modes.mode[c] != ContactMode::Sliding || ws.modes.slip[c] != 0) continue;
    const double v = ws.constrained.contacts[c].gap_rate[0];
    if (v == 0.0) continue;  // no direction yet: the choice below finds the consistent one
    ws.modes.slip[c] = v > 0.0 ? 1 : -1;
    directed = true;
  }
  // a wheel with rolling resistance that turns at the start rolls the way it turns
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    if (!system.contacts()[c].resists_rolling() || ws.modes.mode[c] == ContactMode::Separated ||
        ws.modes.roll[c] != 0)
      continue;
    const double w = ws.constrained.contacts[c].roll_rate;
    if (w == 0.0) continue;
    ws.modes.roll[c] = w > 0.0 ? 1 : -1;
    directed = true;
  }
  if (directed) evaluate(system, ws, t, x);
  const ModeSet before = ws.modes;
  const std::vector<Vector2> force_before = ws.constrained.contact_force;
  const ModeVerdict first = check_modes(system.contacts(), before, ws.constrained,
                                        system.tolerances(), system.cone_lateral(ws));
  if (first) return {};
  const Vector2 bad_force = force_before[first.contact];
  const std::string lateral =
      system.cone_lateral(ws)
          ? ", lateral " + std::to_string(system.cone_lateral(ws)[first.contact]) + " N"
          : std::string();
  const ModeChoice choice = choose_consistent_modes(system, ws, t, x, before);
  if (!choice.found) {
    ws.modes = before;
    const Contact& c = system.contacts()[first.contact];
    throw InputError("initial state: no consistent contact modes at t = " + std::to_string(t) +
                     " s: " + c.spec.name + " " + to_string(before.mode[first.contact]) + " " +
                     to_string(first.fault) + " (shear " + std::to_string(bad_force[0]) +
                     " N, normal " + std::to_string(bad_force[1]) + " N" + lateral +
                     "), and no combination of stuck, sliding and separated is consistent");
  }
  ws.modes = choice.modes;
  evaluate(system, ws, t, x);
  const std::vector<EventKind> trigger(system.contacts().size(), EventKind::None);
  const std::vector<Vector2> no_impulse(system.contacts().size(), Vector2::Zero());
  std::vector<ContactEvent> records =
      make_event_records(system, t, before, choice, trigger, force_before, no_impulse, 0.0);
  for (ContactEvent& e : records) {
    e.at_start = true;
    if (e.contact == system.contacts()[first.contact].spec.name) {
      e.note = std::string("the initial mode was inconsistent: ") + to_string(first.fault);
    }
  }
  return records;
}

EventKind transition_kind(ContactMode from, int slip_from, ContactMode to, int slip_to) {
  if (from == to) {
    return from == ContactMode::Sliding && slip_from != slip_to ? EventKind::SlipReversal
                                                                : EventKind::None;
  }
  if (to == ContactMode::Separated) return EventKind::LiftOff;
  if (from == ContactMode::Separated) return EventKind::Touchdown;
  return to == ContactMode::Sliding ? EventKind::SlipOnset : EventKind::Stick;
}

EventKind name_event(EventKind trigger,
                     ContactMode from,
                     int slip_from,
                     ContactMode to,
                     int slip_to,
                     bool impacted) {
  const EventKind happened = transition_kind(from, slip_from, to, slip_to);
  if (impacted) {
    // a landing that holds, or an impulse that held nothing or changed no mode
    if (from == ContactMode::Separated && to != ContactMode::Separated) return EventKind::Touchdown;
    if (happened == EventKind::None || to == ContactMode::Separated) return EventKind::Impact;
    return happened;
  }
  // the trigger names it where it says more than the mode change: off the end, not a lift-off
  if (trigger == EventKind::OffEdge && happened == EventKind::LiftOff) return EventKind::OffEdge;
  return happened;
}

std::vector<ContactEvent> make_event_records(const System& system,
                                             double t,
                                             const ModeSet& before,
                                             const ModeChoice& choice,
                                             const std::vector<EventKind>& trigger,
                                             const std::vector<Vector2>& force_before,
                                             const std::vector<Vector2>& impulse,
                                             double dissipated) {
  const ModeSet& chosen = choice.modes;
  std::string ambiguity;
  for (const ModeSet& m : choice.alternatives) {
    ambiguity += (ambiguity.empty() ? "" : "; ") + describe_modes(system.contacts(), m);
  }
  std::vector<ContactEvent> records;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    EventKind happened =
        transition_kind(before.mode[c], before.slip[c], chosen.mode[c], chosen.slip[c]);
    // a wheel that keeps its mode but starts or stops turning against its surface
    const bool rolled =
        chosen.mode[c] != ContactMode::Separated && before.roll[c] != chosen.roll[c];
    if (happened == EventKind::None && rolled)
      happened = chosen.roll[c] == 0 ? EventKind::RollStop : EventKind::RollOnset;
    const bool impacted = impulse[c] != Vector2::Zero();
    if (happened == EventKind::None && !impacted) continue;  // an event that changed nothing
    ContactEvent e;
    e.time = t;
    e.contact = system.contacts()[c].spec.name;
    e.kind = happened == EventKind::RollStop || happened == EventKind::RollOnset
                 ? happened
                 : name_event(trigger[c], before.mode[c], before.slip[c], chosen.mode[c],
                              chosen.slip[c], impacted);
    e.roll_from = before.roll[c];
    e.roll_to = chosen.roll[c];
    e.from = before.mode[c];
    e.to = chosen.mode[c];
    e.slip_from = before.slip[c];
    e.slip_to = chosen.slip[c];
    e.force = force_before[c];
    e.impulse = impulse[c];
    e.energy_lost = impacted ? dissipated : 0.0;
    if (!ambiguity.empty()) e.note = "several mode sets are consistent; also: " + ambiguity;
    records.push_back(e);
  }
  return records;
}

}  // namespace sepdyn
