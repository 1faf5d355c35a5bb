// A run's samples: the time series' columns (make_trajectory), which of their costlier groups
// a run computes (sample_groups), and one sample recorded from a state (record_sample,
// append_sample).
#include <algorithm>
#include <cmath>
#include <map>

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/out_of_plane.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/sim/simulate.hpp"

namespace sepdyn {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Contact* first_base_contact(const System& system) {
  for (const Contact& c : system.contacts()) {
    if (c.surface == 0) return &c;
  }
  return nullptr;
}

// a base contact's point, along the base surface's tangent, m
double along_surface(const Contact& c, const ContactKinematics& k) {
  return c.tangent.dot(c.spec.base_point) + k.along;
}

// Columns (name, unit) of the groups a run may leave out (SampleGroups), in the order
// make_trajectory lays them out and append_sample writes them: the one list of each, which
// sample_groups reads too.
using Columns = std::vector<std::pair<std::string, std::string>>;

Columns balance_columns(const System& system) {
  const Model& m = system.model();
  Columns out;
  for (const System::Foot& f : system.feet()) {
    out.emplace_back(m.bodies()[f.body].name + ".cop", "m");
    out.emplace_back(m.bodies()[f.body].name + ".cop_margin", "m");
  }
  if (first_base_contact(system) != nullptr) {
    for (const char* name : {"com_along", "xcom", "margin_of_stability"})
      out.emplace_back(name, "m");
    for (const char* name : {"tipping_ratio", "tipping_margin"}) out.emplace_back(name, "1");
  }
  return out;
}

Columns out_of_plane_columns(const System& system) {
  if (!system.model().has_spin() || system.contacts().empty()) return {};
  Columns out;
  for (const auto& c : system.contacts()) out.emplace_back(c.spec.name + ".lateral", "N");
  out.emplace_back("lateral_load", "N");
  out.emplace_back("lateral_moment_radial", "N m");
  out.emplace_back("lateral_moment_yaw", "N m");
  return out;
}

Columns drive_columns(const Model& m) {
  Columns out;
  for (const BaseCoordinate& b : m.base_coordinates()) {
    const std::string prefix = drive_column_prefix(m, b);
    const char* unit = m.coordinates()[b.index].is_angle ? "N m" : "N";
    out.emplace_back(prefix + ".drive", unit);
    if (b.spec.mode == BaseMode::Dynamic) out.emplace_back(prefix + ".reaction", unit);
  }
  return out;
}

// Each foot's centre of pressure and its margin to the foot's ends (its outermost contact
// points; negative outside, NaN unloaded), then the extrapolated centre of mass and its margin
// of stability to the base of support (the loaded base contacts) (docs/senses.md).
template <typename Put>
void put_balance(const System& system, const Workspace& ws, Put& put) {
  const auto& cd = ws.constrained;
  const auto& contacts = system.contacts();
  for (const System::Foot& f : system.feet()) {
    const auto end = [&](int i) {
      const auto c = static_cast<std::size_t>(i);
      return along_surface(contacts[c], cd.contacts[c]);
    };
    const double cop = system.centre_of_pressure(ws, f);
    put(cop);
    put(std::min(cop - end(f.contacts.front()), end(f.contacts.back()) - cop));
  }
  const Contact* surface = first_base_contact(system);
  if (surface == nullptr) return;
  // the centre of mass relative to the base's surface, and its velocity relative to the base
  const Model& m = system.model();
  const BodyKinematics& base = ws.data.bodies[0];
  const Vector2 d = centre_of_mass(m, ws.data) - base.origin;
  const Vector2 v = centre_of_mass_velocity(m, ws.data) - base.origin_velocity -
                    base.omega * Vector2(-d.y(), d.x());
  const Vector2 p(base.cos * d.x() + base.sin * d.y(), -base.sin * d.x() + base.cos * d.y());
  const Vector2 w(base.cos * v.x() + base.sin * v.y(), -base.sin * v.x() + base.cos * v.y());
  // down, in the base's frame (S's vertical is y), and the line of gravity through the centre
  // of mass down to the surface: its foot, and its length l (the pendulum's, sqrt(g / l))
  const Vector2 down(-base.sin, -base.cos);
  const double height = surface->normal.dot(p - surface->spec.base_point);
  const double length = height / -surface->normal.dot(down);
  const double xcom = height > 0.0 && length > 0.0
                          ? surface->tangent.dot(p + length * down) +
                                surface->tangent.dot(w) / std::sqrt(m.gravity() / length)
                          : kNaN;
  double lo = INFINITY, hi = -INFINITY, foot_lo = INFINITY, foot_hi = -INFINITY;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (contacts[c].surface != 0) continue;
    const double s = along_surface(contacts[c], cd.contacts[c]);
    foot_lo = std::min(foot_lo, s);
    foot_hi = std::max(foot_hi, s);
    if (ws.modes.mode[c] == ContactMode::Separated) continue;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  const double along = surface->tangent.dot(p);
  put(along);
  put(xcom);
  put(lo <= hi ? std::min(xcom - lo, hi - xcom) : kNaN);
  // Graham's tipping criterion from the deck's motion: the specific force f = g - a of the deck
  // point under the centre of mass (a = a_O + alpha x r - w^2 r, and the spin's centripetal
  // part), in the surface's frame. A rigid person's supports carry -m f through the centre of
  // mass, so they meet the surface at along - height f_t / f_n, and an edge of the stance (every
  // contact point on the base, touching or not) unloads when that reaches the other edge. The
  // margin is the nearer of (along - lo) / height and the ratio less (along - hi) / height.
  const Vector2 a_origin = base.origin_jacobian * cd.qdd + base.origin_bias;
  const double alpha = m.bodies()[0].angle_jacobian.dot(cd.qdd);
  const Vector2 r = d;  // from the base's origin, in S
  Vector2 a = a_origin + alpha * Vector2(-r.y(), r.x()) - base.omega * base.omega * r;
  if (m.has_spin()) {
    const double betad = ws.data.qd[m.spin_index()];
    a.x() -= betad * betad * (m.spin_radius() + base.origin.x() + r.x());  // at the com's radius
  }
  const Vector2 f(-a.x(), -m.gravity() - a.y());
  const Vector2 fb(base.cos * f.x() + base.sin * f.y(), -base.sin * f.x() + base.cos * f.y());
  const double ft = surface->tangent.dot(fb), fn = surface->normal.dot(fb);
  const double ratio = fn < 0.0 ? ft / fn : kNaN;
  put(ratio);
  put(foot_lo < foot_hi && height > 0.0
          ? std::min((along - foot_lo) / height - ratio, ratio - (along - foot_hi) / height)
          : kNaN);
}

}  // namespace

std::string drive_column_prefix(const Model& model, const BaseCoordinate& drive) {
  const Coordinate& c = model.coordinates()[static_cast<std::size_t>(drive.index)];
  return c.is_base ? "base." + c.name : c.name;
}

Trajectory make_trajectory(const System& system) {
  const Model& m = system.model();
  Trajectory t;
  t.add_column("time", "s");
  for (const auto& c : m.coordinates()) t.add_column(c.name, c.is_angle ? "rad" : "m");
  for (const auto& c : m.coordinates()) t.add_column(c.name + "d", c.is_angle ? "rad/s" : "m/s");
  for (const auto& a : m.actuators()) t.add_column(a.name, "N m");
  for (const auto& c : system.contacts()) {
    t.add_column(c.spec.name + ".shear", "N");
    t.add_column(c.spec.name + ".normal", "N");
  }
  t.add_column("com_x", "m");
  t.add_column("com_y", "m");
  if (!system.contacts().empty()) t.add_column("cop_x", "m");
  const auto add = [&t](const Columns& columns) {
    for (const auto& [name, unit] : columns) t.add_column(name, unit);
  };
  add(balance_columns(system));
  t.add_column("energy", "J");
  if (m.has_spin()) t.add_column("spin_momentum", "kg m^2/s");
  t.add_column("drift_position", "m");
  t.add_column("drift_velocity", "m/s");
  add(out_of_plane_columns(system));
  add(drive_columns(m));
  for (const auto& [name, unit] : system.controller().state_columns()) t.add_column(name, unit);
  if (system.account_offset() >= 0) {
    t.add_column("work_actuators", "J");
    t.add_column("work_drive", "J");
    t.add_column("friction_dissipation", "J");
    t.add_column("damping_dissipation", "J");
    t.add_column("impact_losses", "J");
    t.add_column("energy_residual", "J");
  }
  for (const auto& c : system.contacts()) {
    t.add_column(c.spec.name + ".mode", "0 stuck, 1 sliding, 2 separated");
    t.add_column(c.spec.name + ".gap", "m");
    t.add_column(c.spec.name + ".slip_velocity", "m/s");
  }
  for (const auto& c : system.contacts()) {
    if (!c.resists_rolling()) continue;
    t.add_column(c.spec.name + ".rolling_moment", "N m");
    t.add_column(c.spec.name + ".roll", "0 held, +1 or -1 turning that way against the surface");
  }
  for (const SystemOptions::Signal& s : system.options().recorded) t.add_column(s.name, s.unit);
  // a model name that is also a recorded quantity's (a coordinate called `time`, an actuator
  // called `energy`, a contact whose `.mode` is a coordinate's name) would make two columns of one
  // name: refuse it, naming both
  std::map<std::string, std::size_t> seen;
  for (std::size_t c = 0; c < t.names().size(); ++c) {
    const auto [at, fresh] = seen.emplace(t.names()[c], c);
    if (!fresh) {
      throw InputError("name '" + t.names()[c] +
                       "': two recorded columns would have it (a coordinate, actuator or contact "
                       "named like another or like a recorded quantity: time, energy, com_x, "
                       "...); rename one");
    }
  }
  return t;
}

void record_sample(const System& system,
                   double t,
                   const Eigen::VectorXd& x,
                   Workspace& ws,
                   Trajectory& trajectory,
                   const SampleGroups& groups) {
  for (int i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw SimulationError("at t = " + std::to_string(t) + " s: state entry " + std::to_string(i) +
                                " is not finite (the simulation diverged)",
                            t);
    }
  }
  SEPDYN_DEMAND(x.size() <= kMaxStateSize);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStateSize, 1> xdot(x.size());
  // the row reads the evaluation's forces; the account is the state's, not its rates
  if (!system.derivative(t, x.data(), xdot.data(), ws, false)) {
    throw SimulationError("at t = " + std::to_string(t) +
                              " s: the dynamics could not be evaluated (singular or non-finite)",
                          t);
  }
  append_sample(system, t, x.data(), ws, trajectory, groups);
}

void append_sample(const System& system,
                   double t,
                   const double* x,
                   const Workspace& ws,
                   Trajectory& trajectory,
                   const SampleGroups& groups) {
  const Model& m = system.model();
  double* const row = trajectory.new_row();
  double* out = row;
  double* const end = out + trajectory.num_columns();
  auto put = [&out, end](double v) {
    SEPDYN_DEMAND(out < end);
    *out++ = v;
  };
  auto leave_out = [&put](std::size_t columns) {
    for (std::size_t k = 0; k < columns; ++k) put(kNaN);
  };
  put(t);
  for (int k = 0; k < m.num_coordinates(); ++k) put(ws.data.q[k]);
  for (int k = 0; k < m.num_coordinates(); ++k) put(ws.data.qd[k]);
  for (int a = 0; a < m.num_actuators(); ++a) put(ws.u[a]);
  const auto& cd = ws.constrained;
  double drift_p = 0.0, drift_v = 0.0, normal_sum = 0.0, normal_moment = 0.0;
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    const Contact& contact = system.contacts()[c];
    const Vector2 f = cd.contact_force[c];
    put(f[0]);
    put(f[1]);
    const ContactMode mode = ws.modes.mode[c];
    if (mode != ContactMode::Separated) {
      const ContactKinematics& k = cd.contacts[c];
      drift_p = std::max(drift_p, std::abs(k.gap[1]));
      drift_v = std::max(drift_v, std::abs(k.gap_rate[1]));
      if (mode == ContactMode::Stuck) {
        drift_p = std::max(drift_p, std::abs(k.gap[0] - ws.modes.anchor[c]));
        drift_v = std::max(drift_v, std::abs(k.gap_rate[0]));
      }
      // position of the contact point along the base surface (contacts between bodies are
      // internal: they support nothing)
      if (contact.surface == 0) {
        const double s = contact.tangent.dot(contact.spec.base_point) + k.along;
        normal_sum += f[1];
        normal_moment += f[1] * s;
      }
    }
  }
  const Vector2 com = centre_of_mass(m, ws.data);
  put(com.x());
  put(com.y());
  if (!system.contacts().empty()) {
    // a torque of the base on the body (an ankle) moves the centre of pressure: the support's
    // moment sum N_i s_i + tau_ccw equals N_total cop
    const std::string& base = m.bodies()[0].name;
    for (int a = 0; a < m.num_actuators(); ++a) {
      const ActuatorSpec& spec = m.actuators()[a];
      if (spec.reaction_body == base) normal_moment += static_cast<int>(spec.sense) * ws.u[a];
    }
    put(normal_sum != 0.0 ? normal_moment / normal_sum : std::numeric_limits<double>::quiet_NaN());
  }
  if (groups.balance)
    put_balance(system, ws, put);
  else
    leave_out(groups.balance_columns);
  const double energy =
      kinetic_energy(m, ws.data) + potential_energy(m, ws.data) + system.compliant_energy(ws);
  const auto energy_column = static_cast<std::size_t>(out - row);
  put(energy);
  if (m.has_spin()) put(spin_angular_momentum(m, ws.data));
  put(drift_p);
  put(drift_v);
  if (!groups.out_of_plane) {
    leave_out(groups.out_of_plane_columns);
  } else if (m.has_spin() && !system.contacts().empty()) {
    OutOfPlaneLoads loads;
    out_of_plane_loads(m, ws.data, system.contacts(), ws.modes, cd.contacts, cd.qdd[m.spin_index()],
                       loads);
    for (std::size_t c = 0; c < system.contacts().size(); ++c) put(loads.lateral[c]);
    put(loads.force);
    put(loads.moment_radial);
    put(loads.moment_yaw_left);
  }
  if (!groups.drives) {
    leave_out(groups.drive_columns);
  } else {
    for (const BaseCoordinate& b : m.base_coordinates()) {
      put(system.drive_load(ws, b.index));
      if (b.spec.mode == BaseMode::Dynamic) put(system.body_reaction(ws, b.index));
    }
  }
  for (int i = 0; i < system.num_controller_states(); ++i) put(x[system.controller_offset() + i]);
  if (const int a = system.account_offset(); a >= 0) {
    const auto entry = [x, a](Account e) { return x[a + static_cast<int>(e)]; };
    put(entry(Account::ActuatorWork));
    put(entry(Account::DriveWork));
    put(0.0 - entry(Account::ContactWork));  // as dissipation (0.0 - : no negative zero)
    put(0.0 - entry(Account::DamperWork));
    put(entry(Account::ImpactLoss));
    // E(t) - E(0) less the works done and the energy dissipated since: zero but for the
    // integration error (the first row is the start)
    const double start = trajectory.num_rows() > 1 ? trajectory.at(0, energy_column) : energy;
    put(energy - start - entry(Account::ActuatorWork) - entry(Account::DriveWork) -
        entry(Account::ContactWork) - entry(Account::DamperWork) + entry(Account::ImpactLoss));
  }
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    put(static_cast<double>(static_cast<int>(ws.modes.mode[c])));
    put(cd.contacts[c].gap[1]);
    put(cd.contacts[c].gap_rate[0]);
  }
  for (std::size_t c = 0; c < system.contacts().size(); ++c) {
    if (!system.contacts()[c].resists_rolling()) continue;
    put(cd.rolling_moment[c]);
    put(static_cast<double>(ws.modes.mode[c] == ContactMode::Separated ? 0 : ws.modes.roll[c]));
  }
  for (const SystemOptions::Signal& s : system.options().recorded) put(s.profile.sample(t).value);
  SEPDYN_DEMAND(out == end);
}

SampleGroups sample_groups(const System& system, const std::vector<std::string>& columns) {
  if (columns.empty()) return {};
  const auto named = [&columns](const Columns& group) {
    return std::any_of(group.begin(), group.end(), [&columns](const auto& g) {
      return std::find(columns.begin(), columns.end(), g.first) != columns.end();
    });
  };
  const Columns balance = balance_columns(system), out_of_plane = out_of_plane_columns(system),
                drives = drive_columns(system.model());
  SampleGroups groups;
  groups.balance = named(balance);
  groups.out_of_plane = named(out_of_plane);
  groups.drives = named(drives);
  groups.balance_columns = balance.size();
  groups.out_of_plane_columns = out_of_plane.size();
  groups.drive_columns = drives.size();
  return groups;
}
}  // namespace sepdyn
