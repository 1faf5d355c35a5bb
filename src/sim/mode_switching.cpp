#include "sepdyn/sim/mode_switching.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/dynamics.hpp"

namespace sepdyn {
namespace {

// tolerances of the complementarity checks, scaled to the system
struct Tolerances {
  double force, velocity, acceleration, gap;
};

Tolerances tolerances(const System& system) {
  const double weight = system.model().body_mass() * std::max(1.0, system.model().gravity());
  // an event is located to about 1e-10 s; the forces and accelerations a mode switch compares
  // are continuous there only to that order
  return {1e-7 * std::max(1.0, weight), 1e-8, 1e-5 * std::max(1.0, system.model().gravity()), 1e-9};
}

// the contact point is past an end of its (finite) surface, or at an end and moving off it
bool beyond_surface(const Contact& contact, const ContactKinematics& k, const Tolerances& tol) {
  const double d = contact.edge_distance(k.gap[0]);
  if (!std::isfinite(d) || d > tol.gap) return false;
  if (d < -tol.gap) return true;
  const bool low_end = k.gap[0] - contact.spec.extent[0] <= contact.spec.extent[1] - k.gap[0];
  return low_end ? k.gap_rate[0] <= 0.0 : k.gap_rate[0] >= 0.0;
}

void evaluate(const System& system, Workspace& ws, double t, const Eigen::VectorXd& x) {
  Eigen::VectorXd xdot(x.size());
  if (!system.derivative(t, x.data(), xdot.data(), ws)) {
    throw SimulationError("at t = " + std::to_string(t) +
                              " s: the dynamics cannot be evaluated while choosing contact modes",
                          t);
  }
}

// ws's last evaluation with its assembled system of Eq. 8 (M_dd, J, W) stored
void evaluate_assembled(const System& system, Workspace& ws, double t, const Eigen::VectorXd& x) {
  evaluate(system, ws, t, x);
  if (ws.constrained.assembled) return;
  assemble_constrained_system(system.contacts(), ws.modes, ws.data, ws.tau, ws.qdd_prescribed,
                              system.options().baumgarte, ws.constrained);
}

// acceleration of a contact's gap along axis (0 tangent, 1 normal) at ws's last evaluation
double gap_acceleration(const Workspace& ws, std::size_t c, int axis) {
  const ContactKinematics& k = ws.constrained.contacts[c];
  return k.jacobian.row(axis).dot(ws.constrained.qdd) + k.bias[axis];
}

std::string describe(const System& system, const ModeSet& m) {
  std::ostringstream out;
  for (std::size_t c = 0; c < m.mode.size(); ++c) {
    out << (c ? ", " : "") << system.contacts()[c].spec.name << " " << to_string(m.mode[c]);
    if (m.mode[c] == ContactMode::Sliding) out << (m.slip[c] > 0 ? "+" : "-");
  }
  return out.str();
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

}  // namespace

bool modes_consistent(
    const System& system, Workspace& ws, double t, const Eigen::VectorXd& x, const ModeSet& modes) {
  const Tolerances tol = tolerances(system);
  ws.modes = modes;
  Eigen::VectorXd xdot(x.size());
  if (!system.derivative(t, x.data(), xdot.data(), ws)) return false;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const Contact& contact = system.contacts()[c];
    if (!contact.spec.unilateral) continue;
    const Vector2 f = ws.constrained.contact_force[c];
    const ContactKinematics& k = ws.constrained.contacts[c];
    // an active contact must not be moving off or into the surface, nor be past its end
    if (modes.mode[c] != ContactMode::Separated &&
        (std::abs(k.gap_rate[1]) > 1e3 * tol.velocity || beyond_surface(contact, k, tol))) {
      return false;
    }
    switch (modes.mode[c]) {
      case ContactMode::Stuck:
        if (std::abs(k.gap_rate[0]) > 1e3 * tol.velocity) return false;
        if (f[1] < -tol.force) return false;
        if (std::abs(f[0]) > contact.spec.friction_static * f[1] + tol.force) return false;
        break;
      case ContactMode::Sliding:
        if (f[1] < -tol.force) return false;
        // kinetic friction opposes the slip: a moving contact slides the way it moves
        if (std::abs(k.gap_rate[0]) >= tol.velocity && modes.slip[c] * k.gap_rate[0] < 0.0) {
          return false;
        }
        if (std::abs(k.gap_rate[0]) < tol.velocity &&
            modes.slip[c] * gap_acceleration(ws, c, 0) < -tol.acceleration) {
          return false;
        }
        break;
      case ContactMode::Separated:
        if (k.gap[1] > tol.gap || k.gap_rate[1] > tol.velocity || beyond_surface(contact, k, tol))
          break;
        if (k.gap_rate[1] < -tol.velocity || gap_acceleration(ws, c, 1) < -tol.acceleration)
          return false;
        break;
    }
  }
  return true;
}

std::vector<Vector2> plastic_impact(
    const System& system, Workspace& ws, double t, Eigen::VectorXd& x, const ModeSet& modes) {
  ws.modes = modes;
  evaluate_assembled(system, ws, t, x);  // the active rows J, W and M_dd at (t, x)
  const ConstrainedData& cd = ws.constrained;
  const auto nd = static_cast<Eigen::Index>(cd.dynamic.size());
  const Eigen::MatrixXd M = cd.mass_dd.topLeftCorner(nd, nd);
  const Eigen::MatrixXd J = cd.jacobian.topRows(cd.num_rows),
                        W = cd.force_directions.topRows(cd.num_rows);
  const Eigen::VectorXd v = x.segment(nd, nd);
  // rows' velocities include the prescribed coordinates' part, which the impulse cannot change
  Eigen::VectorXd row_velocity(cd.num_rows);
  int r = 0;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Separated) continue;
    for (int axis = m == ContactMode::Stuck ? 0 : 1; axis < 2; ++axis) {
      row_velocity[r++] = cd.contacts[c].gap_rate[axis];
    }
  }
  const Eigen::MatrixXd minv_wt = M.llt().solve(W.transpose());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J * minv_wt);
  if (!(std::abs(lu.determinant()) > 1e-300)) {
    throw SimulationError("at t = " + std::to_string(t) + " s: the impact problem is singular", t);
  }
  const Eigen::VectorXd impulse = -lu.solve(row_velocity);
  x.segment(nd, nd) = v + minv_wt * impulse;
  std::vector<Vector2> per_contact(system.contacts().size(), Vector2::Zero());
  r = 0;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const ContactMode m = modes.mode[c];
    if (m == ContactMode::Stuck) {
      per_contact[c] = Vector2(impulse[r], impulse[r + 1]);
      r += 2;
    } else if (m == ContactMode::Sliding) {
      const double n = impulse[r++];
      per_contact[c] = Vector2(-system.contacts()[c].spec.friction_kinetic * modes.slip[c] * n, n);
    }
  }
  return per_contact;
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
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i] == 0) continue;
    const std::size_t c = i / kEventsPerContact;
    const EventKind kind = system.event_kind(before, static_cast<int>(i));
    trigger[c] = kind;
    switch (kind) {
      case EventKind::LiftOff:
        proposed.mode[c] = ContactMode::Separated;
        proposed.slip[c] = 0;
        break;
      case EventKind::SlipOnset:
        if (force_before[c][1] < 1e-6 * tolerances(system).force / 1e-7) {
          // the cone closes on a vanishing normal force: the contact is unloading, and leaves
          proposed.mode[c] = ContactMode::Separated;
          proposed.slip[c] = 0;
          trigger[c] = EventKind::LiftOff;
          break;
        }
        // the cone's edge reached: lambda_t = +mu lambda_n (slot 1) holds the body against
        // sliding towards -t
        proposed.mode[c] = ContactMode::Sliding;
        proposed.slip[c] = (i % kEventsPerContact == 1) ? -1 : 1;
        break;
      case EventKind::Stick:
        proposed.mode[c] = ContactMode::Stuck;
        proposed.slip[c] = 0;
        break;
      case EventKind::Touchdown:
        proposed.mode[c] = ContactMode::Stuck;
        proposed.slip[c] = 0;
        break;
      case EventKind::OffEdge:  // off the end of the surface: nothing holds it any more
        proposed.mode[c] = ContactMode::Separated;
        proposed.slip[c] = 0;
        break;
      case EventKind::None:
        break;
    }
  }
  // a contact closing on the surface within a hair of it lands together with the one that
  // triggered (a symmetric landing finds one root a few 1e-10 s before the other)
  const auto triggered = [&trigger](EventKind kind) {
    return std::find(trigger.begin(), trigger.end(), kind) != trigger.end();
  };
  if (triggered(EventKind::Touchdown)) {
    const Tolerances tol = tolerances(system);
    for (std::size_t c = 0; c < nc; ++c) {
      const ContactKinematics& k = ws.constrained.contacts[c];
      if (contacts[c].spec.unilateral && before.mode[c] == ContactMode::Separated &&
          trigger[c] == EventKind::None && k.gap[1] < 10.0 * tol.gap && k.gap_rate[1] < 0.0 &&
          !beyond_surface(contacts[c], k, tol)) {
        trigger[c] = EventKind::Touchdown;
        proposed.mode[c] = ContactMode::Stuck;
        proposed.slip[c] = 0;
      }
    }
  }
  // likewise a contact unloaded to within a hair of zero leaves with the one that lifted off:
  // its own root may lie 1e-14 s later, and once its force starts at or below zero the root
  // finding cannot see it cross. If it must stay (its gap would close), the mode choice below
  // finds the proposal inconsistent and keeps it.
  if (triggered(EventKind::LiftOff)) {
    const Tolerances tol = tolerances(system);
    for (std::size_t c = 0; c < nc; ++c) {
      if (contacts[c].spec.unilateral && before.mode[c] != ContactMode::Separated &&
          trigger[c] == EventKind::None && force_before[c][1] < 10.0 * tol.force) {
        trigger[c] = EventKind::LiftOff;
        proposed.mode[c] = ContactMode::Separated;
        proposed.slip[c] = 0;
      }
    }
  }
  // the gap closing beyond the surface's end is no touchdown: the point passes the end
  for (std::size_t c = 0; c < nc; ++c) {
    if (trigger[c] == EventKind::Touchdown &&
        beyond_surface(contacts[c], ws.constrained.contacts[c], tolerances(system))) {
      trigger[c] = EventKind::None;
      proposed.mode[c] = ContactMode::Separated;
    }
  }
  // a grazing touchdown (no closing speed) needs no impact: let the mode choice decide
  for (std::size_t c = 0; c < nc; ++c) {
    if (trigger[c] == EventKind::Touchdown &&
        ws.constrained.contacts[c].gap_rate[1] > -1e3 * tolerances(system).velocity) {
      trigger[c] = EventKind::None;
      proposed.mode[c] = ContactMode::Separated;
    }
  }
  // touchdown: plastic impact, stuck if the impulse lies in the friction cone, else sliding
  std::vector<Vector2> impulse(nc, Vector2::Zero());
  Eigen::VectorXd x_before_impact;
  const bool impact = triggered(EventKind::Touchdown);
  if (impact) {
    // velocities the bodies arrive with
    ws.modes = before;
    evaluate(system, ws, t, x);
    std::vector<double> arriving_slip(nc, 0.0);
    for (std::size_t c = 0; c < nc; ++c) arriving_slip[c] = ws.constrained.contacts[c].gap_rate[0];
    x_before_impact = x;
    const Eigen::VectorXd& x_before = x_before_impact;
    for (int attempt = 0; attempt < 2; ++attempt) {
      x = x_before;
      impulse = plastic_impact(system, ws, t, x, proposed);
      bool inside = true;
      for (std::size_t c = 0; c < nc; ++c) {
        if (trigger[c] != EventKind::Touchdown || proposed.mode[c] != ContactMode::Stuck) continue;
        if (std::abs(impulse[c][0]) > contacts[c].spec.friction_static * impulse[c][1]) {
          proposed.mode[c] = ContactMode::Sliding;  // a sliding impact
          proposed.slip[c] = arriving_slip[c] >= 0.0 ? 1 : -1;
          inside = false;
        }
      }
      if (inside) break;
    }
    for (std::size_t c = 0; c < nc; ++c) {
      if (trigger[c] == EventKind::Touchdown && impulse[c][1] < 0.0) {
        throw SimulationError("at t = " + std::to_string(t) + " s: the touchdown of " +
                                  contacts[c].spec.name + " needs a pulling impulse (" +
                                  std::to_string(impulse[c][1]) + " N s): no consistent impact",
                              t);
      }
    }
  }
  // a contact that sticks or lands is held where it is
  ws.modes = before;
  evaluate(system, ws, t, x);
  for (std::size_t c = 0; c < nc; ++c) {
    if (trigger[c] == EventKind::Stick || trigger[c] == EventKind::Touchdown) {
      proposed.anchor[c] = ws.constrained.contacts[c].gap[0];
    }
  }
  ModeSet chosen = proposed;
  if (!modes_consistent(system, ws, t, x, proposed)) {
    // every combination, fewest changes from the proposal first
    std::vector<std::pair<int, ModeSet>> candidates;
    const Tolerances tol = tolerances(system);
    ws.modes = proposed;
    evaluate(system, ws, t, x);
    std::vector<std::vector<std::pair<ContactMode, int>>> options(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      if (!contacts[c].spec.unilateral) {
        options[c] = {{proposed.mode[c], proposed.slip[c]}};
        continue;
      }
      const ContactKinematics& k = ws.constrained.contacts[c];
      if (k.gap[1] > tol.gap || beyond_surface(contacts[c], k, tol)) {
        options[c] = {{ContactMode::Separated, 0}};  // not touching: nothing else is possible
      } else {
        options[c] = {{ContactMode::Stuck, 0},
                      {ContactMode::Sliding, 1},
                      {ContactMode::Sliding, -1},
                      {ContactMode::Separated, 0}};
      }
    }
    std::vector<std::size_t> pick(nc, 0);
    while (true) {
      ModeSet m = proposed;
      int changes = 0;
      for (std::size_t c = 0; c < nc; ++c) {
        m.mode[c] = options[c][pick[c]].first;
        m.slip[c] = options[c][pick[c]].second;
        if (m.mode[c] == ContactMode::Stuck && proposed.mode[c] != ContactMode::Stuck) {
          m.anchor[c] = ws.constrained.contacts[c].gap[0];
        }
        changes += (m.mode[c] != proposed.mode[c] || m.slip[c] != proposed.slip[c]) ? 1 : 0;
      }
      candidates.emplace_back(changes, m);
      std::size_t c = 0;
      while (c < nc && ++pick[c] == options[c].size()) pick[c++] = 0;
      if (c == nc) break;
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    bool found_one = false;
    for (const auto& [changes, m] : candidates) {
      if (modes_consistent(system, ws, t, x, m)) {
        chosen = m;
        found_one = true;
        break;
      }
    }
    if (!found_one) {
      throw SimulationError("at t = " + std::to_string(t) +
                                " s: no contact mode is consistent (no combination of stuck, "
                                "sliding and separated satisfies complementarity: Painleve's "
                                "paradox?); the modes were " +
                                describe(system, before) + " and the event " +
                                describe_trigger(system, trigger),
                            t);
    }
  }
  ws.modes = chosen;
  evaluate_assembled(system, ws, t, x);
  // energy the impact dissipates (Kelvin): 1/2 dv' M dv over the dynamic coordinates; with a
  // still base this is the kinetic energy lost, with a moving prescribed base the base's work
  // during the impact makes the two differ
  double dissipated = 0.0;
  if (impact) {
    const auto nd = static_cast<Eigen::Index>(ws.constrained.dynamic.size());
    const Eigen::VectorXd dv = x.segment(nd, nd) - x_before_impact.segment(nd, nd);
    dissipated = 0.5 * dv.dot(ws.constrained.mass_dd.topLeftCorner(nd, nd) * dv);
  }
  std::vector<ContactEvent> records;
  for (std::size_t c = 0; c < nc; ++c) {
    const bool changed = chosen.mode[c] != before.mode[c] || chosen.slip[c] != before.slip[c];
    if (!changed && trigger[c] == EventKind::None) continue;
    ContactEvent e;
    e.time = t;
    e.contact = contacts[c].spec.name;
    e.kind = trigger[c];
    e.from = before.mode[c];
    e.to = chosen.mode[c];
    e.force = force_before[c];
    e.impulse = impulse[c];
    e.energy_lost = trigger[c] == EventKind::Touchdown ? dissipated : 0.0;
    records.push_back(e);
  }
  return records;
}

}  // namespace sepdyn
