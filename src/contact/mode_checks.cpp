#include "sepdyn/contact/mode_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sepdyn {

ContactTolerances ContactTolerances::for_body(double mass, double gravity) {
  ContactTolerances tol;
  const double weight = std::max(1.0, mass * std::max(1.0, gravity));
  const double g = std::max(1.0, gravity);
  tol.force *= weight;
  tol.unloaded_force *= weight;
  tol.simultaneous_force *= weight;
  tol.acceleration *= g;
  return tol;
}

const char* to_string(ModeFault fault) {
  switch (fault) {
    case ModeFault::None:
      return "consistent";
    case ModeFault::Pulling:
      return "its normal force pulls";
    case ModeFault::OutsideCone:
      return "its shear exceeds the friction cone";
    case ModeFault::MovingOnSurface:
      return "it is stuck but moves along the surface";
    case ModeFault::MovingOffSurface:
      return "it is active but moves off or into the surface";
    case ModeFault::BeyondSurface:
      return "it is active but past an end of its surface";
    case ModeFault::FrictionAlongSlip:
      return "it slides against its slip direction (friction would do work)";
    case ModeFault::SlipNotStarting:
      return "at zero slip speed it does not accelerate along its slip direction";
    case ModeFault::FallingIntoSurface:
      return "it is separated but falls into the surface";
    case ModeFault::TurningWhileHeld:
      return "its rolling resistance holds it but it turns against the surface";
    case ModeFault::OutsideRollingBound:
      return "holding it needs more moment than its rolling resistance gives";
    case ModeFault::TurningAgainstRoll:
      return "it turns against its roll direction (its rolling resistance would do work)";
    case ModeFault::RollNotStarting:
      return "at zero rate it does not turn the way it is said to roll";
  }
  return "?";
}

bool beyond_surface(const Contact& contact,
                    const ContactKinematics& k,
                    const ContactTolerances& tol) {
  const double d = contact.edge_distance(k.along);
  if (!std::isfinite(d) || d > tol.gap) return false;
  if (d < -tol.gap) return true;
  const bool low_end = k.along - contact.spec.extent[0] <= contact.spec.extent[1] - k.along;
  return low_end ? k.gap_rate[0] <= 0.0 : k.gap_rate[0] >= 0.0;
}

double gap_acceleration(const ConstrainedData& data, std::size_t c, int axis) {
  const ContactKinematics& k = data.contacts[c];
  return k.jacobian.row(axis).dot(data.qdd) + k.bias[axis];
}

namespace {

// Coulomb's law on a touching wheel's rotation against its surface (rates and accelerations
// in rad/s, rad/s^2: the tolerances over the radius)
ModeFault rolling_fault(const Contact& contact,
                        int roll,
                        const ConstrainedData& data,
                        std::size_t c,
                        const ContactTolerances& tol) {
  const double R = contact.spec.radius;
  const double rate = data.contacts[c].roll_rate;
  const double moment = data.rolling_moment[c];
  if (roll == 0) {
    if (std::abs(rate) > tol.active_gap_rate / R) return ModeFault::TurningWhileHeld;
    if (std::abs(moment) > contact.rolling_bound(data.contact_force[c][1]) + tol.force * R)
      return ModeFault::OutsideRollingBound;
  } else if (std::abs(rate) >= tol.velocity / R) {
    if (roll * rate < 0.0) return ModeFault::TurningAgainstRoll;
  } else if (roll * contact.roll_jacobian.dot(data.qdd) < -tol.acceleration / R) {
    return ModeFault::RollNotStarting;
  }
  return ModeFault::None;
}

ModeFault contact_fault(const Contact& contact,
                        ContactMode mode,
                        int slip,
                        int roll,
                        const ConstrainedData& data,
                        std::size_t c,
                        const ContactTolerances& tol,
                        double lateral) {
  const Vector2 f = data.contact_force[c];
  const ContactKinematics& k = data.contacts[c];
  if (mode != ContactMode::Separated) {
    if (beyond_surface(contact, k, tol)) return ModeFault::BeyondSurface;
    if (std::abs(k.gap_rate[1]) > tol.active_gap_rate) return ModeFault::MovingOffSurface;
    if (f[1] < -tol.force) return ModeFault::Pulling;
  }
  switch (mode) {
    case ContactMode::Stuck:
      if (std::abs(k.gap_rate[0]) > tol.active_gap_rate) return ModeFault::MovingOnSurface;
      if (std::hypot(f[0], lateral) > contact.spec.friction_static * f[1] + tol.force)
        return ModeFault::OutsideCone;
      break;
    case ContactMode::Sliding:
      // kinetic friction opposes the slip: a moving contact slides the way it moves
      if (std::abs(k.gap_rate[0]) >= tol.velocity) {
        if (slip * k.gap_rate[0] < 0.0) return ModeFault::FrictionAlongSlip;
      } else if (slip * gap_acceleration(data, c, 0) < -tol.acceleration) {
        return ModeFault::SlipNotStarting;
      }
      break;
    case ContactMode::Separated:
      if (k.gap[1] > tol.gap || k.gap_rate[1] > tol.velocity || beyond_surface(contact, k, tol))
        break;
      if (k.gap_rate[1] < -tol.velocity || gap_acceleration(data, c, 1) < -tol.acceleration)
        return ModeFault::FallingIntoSurface;
      break;
  }
  if (mode != ContactMode::Separated && contact.resists_rolling())
    return rolling_fault(contact, roll, data, c, tol);
  return ModeFault::None;
}

}  // namespace

ModeVerdict check_modes(const std::vector<Contact>& contacts,
                        const ModeSet& modes,
                        const ConstrainedData& data,
                        const ContactTolerances& tol,
                        const double* lateral) {
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!contacts[c].spec.unilateral) continue;
    const ModeFault fault = contact_fault(contacts[c], modes.mode[c], modes.slip[c], modes.roll[c],
                                          data, c, tol, lateral ? lateral[c] : 0.0);
    if (fault != ModeFault::None) return {fault, c};
  }
  return {};
}

std::string describe_modes(const std::vector<Contact>& contacts, const ModeSet& modes) {
  std::ostringstream out;
  for (std::size_t c = 0; c < modes.mode.size(); ++c) {
    out << (c ? ", " : "") << contacts[c].spec.name << " " << to_string(modes.mode[c]);
    if (modes.mode[c] == ContactMode::Sliding) out << (modes.slip[c] > 0 ? "+" : "-");
    if (modes.mode[c] != ContactMode::Separated && contacts[c].resists_rolling())
      out << (modes.roll[c] == 0 ? " held" : modes.roll[c] > 0 ? " rolling+" : " rolling-");
  }
  return out.str();
}

std::vector<ModeOption> possible_modes(const Contact& contact,
                                       ContactMode current,
                                       int current_slip,
                                       const ContactKinematics& k,
                                       const ContactTolerances& tol) {
  if (!contact.spec.unilateral) return {{current, current_slip, 0}};
  if (k.gap[1] > tol.gap || beyond_surface(contact, k, tol)) {
    return {{ContactMode::Separated, 0, 0}};  // not touching: nothing else is possible
  }
  std::vector<ModeOption> touching;
  if (contact.frictionless()) {  // cannot stick; which way it slides makes no difference
    touching = {{ContactMode::Sliding, current_slip != 0 ? current_slip : 1, 0}};
  } else {
    touching = {
        {ContactMode::Stuck, 0, 0}, {ContactMode::Sliding, 1, 0}, {ContactMode::Sliding, -1, 0}};
  }
  std::vector<ModeOption> out;
  for (const ModeOption& o : touching) {
    out.push_back(o);
    if (!contact.resists_rolling()) continue;
    out.push_back({o.mode, o.slip, 1});
    out.push_back({o.mode, o.slip, -1});
  }
  out.push_back({ContactMode::Separated, 0, 0});
  return out;
}

}  // namespace sepdyn
