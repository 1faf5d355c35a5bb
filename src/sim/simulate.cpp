#include "sepdyn/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/out_of_plane.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/sim/state_history.hpp"

namespace sepdyn {
namespace {

// Adds an event's records to the run's. Switches repeated at one instant (an event, then the
// modes it leads to) are one event per contact: the first's modes and force before, the last's
// after, the impulses and losses summed; one that ends where it began is dropped.
void append_events(std::vector<ContactEvent>& events, const std::vector<ContactEvent>& records) {
  for (const ContactEvent& r : records) {
    auto same = std::find_if(events.rbegin(), events.rend(), [&r](const ContactEvent& e) {
      return e.contact == r.contact && std::abs(e.time - r.time) < 1e-10;
    });
    if (same == events.rend()) {
      events.push_back(r);
      continue;
    }
    ContactEvent& e = *same;
    e.to = r.to;
    e.slip_to = r.slip_to;
    e.impulse += r.impulse;
    e.energy_lost += r.energy_lost;
    if (!r.note.empty()) e.note = r.note;
    const bool impacted = e.impulse != Vector2::Zero();
    e.kind = name_event(e.kind, e.from, e.slip_from, e.to, e.slip_to, impacted);
    const EventKind happened = transition_kind(e.from, e.slip_from, e.to, e.slip_to);
    if (happened == EventKind::None && !impacted) events.erase(std::next(same).base());
  }
}

// The times the run lands on and restarts its solver at, so that no step, and no multistep
// history, straddles one:
// - where a delay carries a discontinuity forward: a restart (the start, an event) at t0 leaves
//   a jump in x' there, which the delayed feedback repeats, one derivative smoother, at t0 + tau,
//   t0 + 2 tau, ... (and at sums of different delays), the first kOrders of them;
// - with BDF's unit-scaled Jacobian, where an input of time starts or stops moving
//   (System::input_breakpoints): with an accurate Jacobian BDF's steps through a quiet stretch
//   are long enough to pass over a platform's short ramp.
class Breakpoints {
 public:
  // inputs sorted, as System::input_breakpoints gives them
  Breakpoints(std::vector<double> delays, std::vector<double> inputs)
      : delays_(std::move(delays)), inputs_(std::move(inputs)) {
    SEPDYN_DEMAND(std::is_sorted(inputs_.begin(), inputs_.end()));
  }
  // none at all: the solver runs without a stop time
  bool none() const { return delays_.empty() && inputs_.empty(); }
  void add_restart(double t0) {
    add_sums(t0, 0);
    std::sort(delayed_.begin(), delayed_.end());
  }
  // the next delayed discontinuity or input breakpoint after t (those up to t are dropped), or
  // infinity
  double next(double t) { return std::min(next_after(delayed_, t), next_after(inputs_, t)); }

 private:
  static constexpr int kOrders = 3;
  static double next_after(std::vector<double>& times, double t) {
    const double eps = 1e-12 * std::max(1.0, std::abs(t));
    times.erase(times.begin(), std::upper_bound(times.begin(), times.end(), t + eps));
    return times.empty() ? INFINITY : times.front();
  }
  void add_sums(double t, int depth) {
    if (depth == kOrders) return;
    for (double d : delays_) {
      delayed_.push_back(t + d);
      add_sums(t + d, depth + 1);
    }
  }
  std::vector<double> delays_;
  std::vector<double> delayed_, inputs_;  // pending, sorted
};

}  // namespace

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

namespace {

// The columns of the stop conditions, checked against the trajectory's names.
std::vector<std::size_t> stop_columns(const std::vector<StopCondition>& stops,
                                      const Trajectory& tr) {
  std::vector<std::size_t> columns;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string field = "simulation.stop_when[" + std::to_string(i) + "]";
    const auto& names = tr.names();
    const auto found = std::find(names.begin(), names.end(), stops[i].column);
    if (found == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(field + ".column = " + stops[i].column +
                       ": not a column of this run (columns: " + known + ")");
    }
    check_input(stops[i].below < stops[i].above, field + ".below", stops[i].below,
                "must be below `above` (" + std::to_string(stops[i].above) + ")");
    columns.push_back(static_cast<std::size_t>(found - names.begin()));
  }
  return columns;
}

// The first stop condition the last sample meets, described; empty if none.
std::string met_stop(const std::vector<StopCondition>& stops,
                     const std::vector<std::size_t>& columns,
                     const Trajectory& tr) {
  const std::size_t row = tr.num_rows() - 1;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const double v = tr.at(row, columns[i]);
    const bool below = v < stops[i].below;
    const bool above = v > stops[i].above;
    if (!below && !above) continue;
    std::ostringstream out;
    out << stops[i].column << " = " << v << (below ? " < " : " > ")
        << (below ? stops[i].below : stops[i].above) << " (simulation.stop_when[" << i << "])";
    return out.str();
  }
  return {};
}

}  // namespace

namespace {

// Every check of check_simulation_options but the columns' names, which make_trajectory makes
// (simulate makes its table next). A message is put together only when its check fails: a sweep
// checks every run.
void check_run_options(const System& system, const SimulationOptions& options) {
  check_input(std::isfinite(options.start_time), "simulation.start_time", options.start_time,
              "must be finite (s)");
  check_input(std::isfinite(options.end_time) && options.end_time > options.start_time,
              "simulation.end_time", options.end_time, "must be finite and > start_time (s)");
  check_input(std::isfinite(options.output_interval) && options.output_interval > 0.0,
              "simulation.output_interval", options.output_interval, "must be finite and > 0 (s)");
  check_input(options.max_switches_at_one_instant >= 0, "max_switches_at_one_instant",
              options.max_switches_at_one_instant, "must be >= 0");
  const double t0 = options.start_time, t1 = options.end_time, dt = options.output_interval;
  const double count = std::floor((t1 - t0) / dt + 1e-9);
  const auto fail = [](const char* field, double value, const std::string& rule) {
    throw InputError(detail::field_message(field, value, rule));
  };
  if (!(count < 9e18)) {  // the span's fault as much as the interval's: both are named
    std::ostringstream span;
    span.precision(15);
    span << "gives too many samples over the run from start_time " << t0 << " s to end_time " << t1
         << " s";
    fail("simulation.output_interval", dt, span.str());
  }
  if (options.max_samples > 0.0 && count > options.max_samples) {
    const std::size_t columns = make_trajectory(system).num_columns();
    fail("simulation.output_interval", dt,
         "gives " + std::to_string(static_cast<long long>(count)) +
             " samples over the run, more than the limit of " +
             std::to_string(static_cast<long long>(options.max_samples)) + " (about " +
             std::to_string(static_cast<long long>(count * static_cast<double>(columns) * 8e-6)) +
             " MB in memory); raise the interval or run with --allow-large");
  }
  // an interval lost in the start time's rounding would never advance the run
  if (!(t0 + dt > t0 && t1 - dt < t1)) {
    fail("simulation.output_interval", dt,
         "is below the resolution of the run's times (start_time " + std::to_string(t0) +
             " s): time could not advance");
  }
  if (options.integrator.kind == IntegratorKind::OdeintDopri5 &&
      !system.controller().delays().empty()) {
    // a delay reads the past between steps, as x and x' of the solver's interpolant; Odeint's
    // dense output gives x only
    throw InputError(detail::field_message(
        "simulation.integrator", "'odeint-dopri5'",
        "cannot integrate delayed feedback (the controller has a delay): use cvode-bdf, "
        "cvode-adams or arkode-erk"));
  }
  for (double d : system.controller().delays()) {
    if (!(d < t1 - t0))
      fail("controller.delay", d,
           "must be shorter than the run (" + std::to_string(t1 - t0) + " s)");
  }
  check_input(options.integrator.kind != IntegratorKind::Rk4 ||
                  (t1 - t0) / options.integrator.fixed_step < 1e12,
              "simulation.step", options.integrator.fixed_step,
              "gives more than 1e12 RK4 steps over the run");
}

}  // namespace

void check_simulation_options(const System& system, const SimulationOptions& options) {
  check_run_options(system, options);
  (void)make_trajectory(system);  // a coordinate named `time` clashes: it throws
}

SimulationResult simulate(const System& system,
                          const Eigen::VectorXd& x0,
                          const SimulationOptions& options,
                          const ProgressFn& progress) {
  check_run_options(system, options);  // and make_trajectory, below, the columns' names
  if (x0.size() != system.state_size()) {
    throw InputError(
        detail::field_message("initial state", x0.size(),
                              "expected " + std::to_string(system.state_size()) + " entries"));
  }
  for (int i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0[i])) {
      throw InputError(detail::field_message(
          "initial state", x0[i],
          "entry " + std::to_string(i) +
              " (of the integrated coordinates, rates and integrals) must be finite"));
    }
  }
  const auto start = std::chrono::steady_clock::now();
  SimulationResult result;
  result.trajectory = make_trajectory(system);
  // the samples' rows at once (a growing table is copied and its new pages faulted in at each
  // doubling), up to 64 MB; the run may add a few more, or stop early
  const double expected =
      std::floor((options.end_time - options.start_time) / options.output_interval + 1e-9) + 2.0;
  result.trajectory.reserve_rows(static_cast<std::size_t>(std::min(
      expected,
      8e6 / static_cast<double>(std::max<std::size_t>(1, result.trajectory.num_columns())))));
  const std::vector<std::size_t> stop_at = stop_columns(options.stop_when, result.trajectory);
  for (const std::string& c : options.columns) (void)result.trajectory.column(c);  // or throws
  std::vector<std::string> computed = options.columns;  // and what the stop conditions read
  if (!computed.empty())
    for (const StopCondition& c : options.stop_when) computed.push_back(c.column);
  const SampleGroups groups = sample_groups(system, computed);
  Workspace ws = system.make_workspace();
  IntegratorOptions integrator_options = options.integrator;
  integrator_options.interrupt = options.interrupt;  // stops within a step, not at a sample
  // delayed feedback: steps shorter than the shortest delay, so that a delayed time falls among
  // the steps already taken (docs/senses.md)
  const std::vector<double> delays = system.controller().delays();
  if (!delays.empty()) {
    const double shortest = *std::min_element(delays.begin(), delays.end());
    auto& o = integrator_options;
    o.max_step = o.max_step > 0.0 ? std::min(o.max_step, shortest) : shortest;
    o.fixed_step = std::min(o.fixed_step, shortest);
  }
  auto integrator = make_integrator(system, integrator_options);
  const double t0 = options.start_time, t1 = options.end_time, dt = options.output_interval;
  std::unique_ptr<StateHistory> history;
  const bool lands_on_inputs = integrator_options.kind == IntegratorKind::CvodeBdf &&
                               integrator_options.jacobian == BdfJacobian::UnitScaled;
  Breakpoints breakpoints(delays,
                          lands_on_inputs ? system.input_breakpoints() : std::vector<double>{});
  if (!delays.empty()) {
    const double longest = *std::max_element(delays.begin(), delays.end());
    history = std::make_unique<StateHistory>(system, 2.0 * longest);
    integrator->record_steps(history.get());
    integrator->workspace().past = ws.past = history.get();
  }
  Eigen::VectorXd x = x0;
  Eigen::VectorXd xdot(x0.size());
  // after a (re)start at t: the history's point there (the right limit at an impact), the
  // discontinuities it carries forward, and the next one as the solver's stop time
  auto restart_history = [&](double t_restart) {
    if (history) {
      if (!system.derivative(t_restart, x.data(), xdot.data(), ws)) {
        throw SimulationError(
            "at t = " + std::to_string(t_restart) +
                " s: the dynamics could not be evaluated (singular or non-finite)",
            t_restart);
      }
      history->record(t_restart, x.data(), xdot.data());
      breakpoints.add_restart(t_restart);
    }
    if (!breakpoints.none()) integrator->set_stop_time(std::min(breakpoints.next(t_restart), t1));
  };
  const double count = std::floor((t1 - t0) / dt + 1e-9);
  const long samples = static_cast<long>(count);
  double t = t0;
  try {
    // the past before the start, before anything evaluates the dynamics: the mode search and
    // the solver's reset read it too
    if (history) history->start(t0, x.data(), options.initial_history);
    integrator->reset(t0, x);
    // modes that cannot hold at the start (a foot that would pull, a shear outside the cone)
    // become the consistent ones, as an event at the start
    // (and a contact given as sliding takes its slip direction from the start's velocity)
    const ModeSet given = integrator->workspace().modes;
    result.events = resolve_initial_modes(system, integrator->workspace(), t0, x);
    if (integrator->workspace().modes != given) integrator->reset(t0, x);
    ws.modes = integrator->workspace().modes;
    // the controller's filters start on their signals there, and the past holds them so
    if (system.num_controller_states() > 0) {
      if (!system.start_controller_states(t0, x.data(), ws)) {
        throw SimulationError("at t = " + std::to_string(t0) +
                                  " s: the dynamics could not be evaluated (singular or "
                                  "non-finite)",
                              t0);
      }
      if (history) history->start(t0, x.data(), options.initial_history);
      integrator->reset(t0, x);
    }
    restart_history(t0);
    record_sample(system, t0, x, ws, result.trajectory, groups);
    if (options.on_sample) options.on_sample(result.trajectory);
    result.stopped_by = met_stop(options.stop_when, stop_at, result.trajectory);
    result.stopped_at_event = options.stop_at_first_event && !result.events.empty();
    // a run of switches without time advancing is a chattering loop, not physics
    int switches_here = 0;
    double last_event = -INFINITY;
    for (long i = 1; !result.stopped_at_event && result.stopped_by.empty() && i <= samples + 1;
         ++i) {
      // the last sample lands on end_time even when it is not a multiple of the interval
      const double next = i <= samples ? t0 + static_cast<double>(i) * dt : t1;
      const double eps = 1e-12 * std::max(1.0, std::abs(next));
      if (next <= t + eps) continue;
      while (true) {
        const double breakpoint = breakpoints.next(t);
        const bool to_breakpoint = breakpoint < next - eps;
        const AdvanceResult a = integrator->advance(to_breakpoint ? breakpoint : next, x);
        if (!a.event && to_breakpoint) {
          // a discontinuity a delay carried forward, or an input's start or end: the solver
          // starts afresh past it
          t = breakpoint;
          integrator->reset(t, x);
          integrator->set_stop_time(std::min(breakpoints.next(t), t1));
          continue;
        }
        if (!a.event) break;
        Workspace& iws = integrator->workspace();
        if (options.stop_at_first_event) {
          // record what triggered, without resolving the new modes
          ws.modes = iws.modes;
          record_sample(system, a.time, x, ws, result.trajectory, groups);
          if (options.on_sample) options.on_sample(result.trajectory);
          const std::vector<int>& found = integrator->events_found();
          for (int f = 0; f < static_cast<int>(found.size()); ++f) {
            if (found[static_cast<std::size_t>(f)] == 0) continue;
            const auto c = static_cast<std::size_t>(f / kEventsPerContact);
            ContactEvent e;
            e.time = a.time;
            e.contact = system.contacts()[c].spec.name;
            e.kind = system.event_kind(ws.modes, f);
            e.from = e.to = ws.modes.mode[c];
            e.force = ws.constrained.contact_force[c];
            result.events.push_back(e);
          }
          result.stopped_at_event = true;
          break;
        }
        const auto records = switch_modes(system, iws, a.time, x, integrator->events_found());
        append_events(result.events, records);
        switches_here = std::abs(a.time - last_event) < 1e-10 ? switches_here + 1 : 1;
        last_event = a.time;
        if (switches_here > options.max_switches_at_one_instant) {
          throw SimulationError(
              "at t = " + std::to_string(a.time) + " s: the contact modes chatter (" +
                  std::to_string(switches_here) + " switches without time advancing)",
              a.time);
        }
        integrator->reset(a.time, x);
        ws.modes = iws.modes;
        restart_history(a.time);
        t = a.time;
        if (next - a.time <= eps) break;  // the event fell on the output time itself
      }
      if (result.stopped_at_event) break;
      t = next;
      // a breakpoint on the output time was landed on as the solver's stop time: the next one
      // is its stop time now
      if (lands_on_inputs && !breakpoints.none())
        integrator->set_stop_time(std::min(breakpoints.next(t), t1));
      // a sample where the integrator last evaluated the system (the event functions at a step's
      // end that fell on the output time) reuses that evaluation
      if (const Workspace* held = integrator->evaluation_at(t, x)) {
        append_sample(system, t, x.data(), *held, result.trajectory, groups);
      } else {
        // (ws holds the integrator's modes: they change only at the start and at events, and
        // ws takes them there)
        record_sample(system, t, x, ws, result.trajectory, groups);
      }
      if (options.on_sample) options.on_sample(result.trajectory);
      if (!options.stop_when.empty())
        result.stopped_by = met_stop(options.stop_when, stop_at, result.trajectory);
      if (progress) progress(t, t1);
      if (options.interrupt && options.interrupt->load()) {  // between steps (RK4's last one)
        throw SimulationError("interrupted at t = " + std::to_string(t) + " s", t);
      }
    }
    result.completed = true;
  } catch (const SimulationError& e) {
    result.error = e.what();
    result.failed_at = e.time();
    result.interrupted = options.interrupt && options.interrupt->load();
  }
  result.stats = integrator->stats();
  // the integrator's evaluations (its solver's, the event checks', the mode switches') and the
  // samples' that could not share one
  result.stats.model_evaluations = integrator->workspace().evaluations + ws.evaluations;
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sepdyn
