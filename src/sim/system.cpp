#include "sepdyn/sim/system.hpp"

#include <algorithm>
#include <cmath>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {

Workspace::Workspace(const Model& model, std::size_t num_contacts)
    : data(model), constrained(model, num_contacts) {
  const int n = model.num_coordinates();
  qdd_prescribed = VectorN::Zero(n);
  tau = VectorN::Zero(n);
  servo = VectorN::Zero(n);
  applied = VectorN::Zero(n);
  u = VectorU::Zero(model.num_actuators());
  u_offset = VectorU::Zero(model.num_actuators());
  modes = ModeSet(std::vector<ContactMode>(num_contacts, ContactMode::Stuck));
}

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::None:
      return "none";
    case EventKind::LiftOff:
      return "lift-off";
    case EventKind::SlipOnset:
      return "slip";
    case EventKind::Stick:
      return "stick";
    case EventKind::Touchdown:
      return "touchdown";
    case EventKind::OffEdge:
      return "off-edge";
    case EventKind::SlipReversal:
      return "slip reversal";
    case EventKind::Impact:
      return "impact";
    case EventKind::RollOnset:
      return "roll";
    case EventKind::RollStop:
      return "roll stop";
  }
  return "?";
}

Workspace System::make_workspace() const {
  Workspace ws(model_, contacts_.size());
  ws.modes = initial_modes_;
  ws.profiles.resize(prescribed_.size() + servos_.size());
  ws.signals.assign(signals_.size(), 0.0);
  return ws;
}

int System::num_events() const {
  for (const auto& c : contacts_) {
    if (c.spec.unilateral) return kEventsPerContact * static_cast<int>(contacts_.size());
  }
  return 0;
}

EventKind System::event_kind(const ModeSet& modes, int i) const {
  const std::size_t c = static_cast<std::size_t>(i / kEventsPerContact);
  const int slot = i % kEventsPerContact;
  if (!contacts_[c].spec.unilateral) return EventKind::None;
  if (slot >= 3) {
    if (modes.mode[c] == ContactMode::Separated || !contacts_[c].resists_rolling())
      return EventKind::None;
    return modes.roll[c] == 0 ? EventKind::RollOnset
                              : (slot == 3 ? EventKind::RollStop : EventKind::None);
  }
  switch (modes.mode[c]) {
    case ContactMode::Stuck:
      return slot == 0 ? EventKind::LiftOff : EventKind::SlipOnset;
    case ContactMode::Sliding:
      return slot == 0 ? EventKind::LiftOff : slot == 1 ? EventKind::Stick : EventKind::OffEdge;
    case ContactMode::Separated:
      return slot == 0 ? EventKind::Touchdown : EventKind::None;
  }
  return EventKind::None;
}

void System::events(const Workspace& ws, double* g) const {
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    double* gc = g + kEventsPerContact * c;
    std::fill(gc, gc + kEventsPerContact, 1.0);  // unused slots never cross zero
    if (!contacts_[c].spec.unilateral) continue;
    const Vector2 f = ws.constrained.contact_force[c];
    const ContactKinematics& k = ws.constrained.contacts[c];
    const double mu = contacts_[c].spec.friction_static;
    if (contacts_[c].resists_rolling() && ws.modes.mode[c] != ContactMode::Separated) {
      const int roll = ws.modes.roll[c];
      if (roll == 0) {
        // held: the moment reaches +bound (it turns back, roll -1) or -bound (roll +1)
        const double bound = contacts_[c].rolling_bound(f[1]);
        gc[3] = bound - ws.constrained.rolling_moment[c];
        gc[4] = bound + ws.constrained.rolling_moment[c];
      } else {
        // rolling: its rate reaches a hair past 0, as a sliding contact's stick
        gc[3] = roll * k.roll_rate + tolerances_.reversal_speed / contacts_[c].spec.radius;
      }
    }
    switch (ws.modes.mode[c]) {
      case ContactMode::Stuck: {
        // the in-plane shear the cone holds: mu_s lambda_n, or with the lateral load its share
        // sqrt((mu_s lambda_n)^2 - lateral^2) (0 once the lateral load alone fills the cone)
        double limit = mu * f[1];
        if (total_cone_) {
          const double lateral = ws.out_of_plane.lateral[c];
          limit = std::sqrt(std::max(0.0, limit * limit - lateral * lateral));
          if (f[1] < 0.0) limit = -limit;
        }
        gc[0] = f[1];          // lift-off: lambda_n -> 0
        gc[1] = limit - f[0];  // slip towards -t: lambda_t -> +limit
        gc[2] = limit + f[0];  // slip towards +t: lambda_t -> -limit
        break;
      }
      case ContactMode::Sliding:
        gc[0] = f[1];
        // stick, or reversal: the slip velocity reaches a hair past 0 (so that a contact that
        // starts sliding at zero speed and turns back crosses it too)
        // (a frictionless contact slides either way alike: no stick or reversal to find)
        if (!contacts_[c].frictionless())
          gc[1] = ws.modes.slip[c] * k.gap_rate[0] + tolerances_.reversal_speed;
        // off the end: the distance to the nearer end of a finite surface reaches 0
        if (std::isfinite(contacts_[c].edge_distance(k.along)))
          gc[2] = contacts_[c].edge_distance(k.along);
        break;
      case ContactMode::Separated:
        gc[0] = k.gap[1];  // touchdown: the normal gap closes
        break;
    }
  }
}

System::System(Model model,
               std::vector<ContactSpec> contacts,
               std::unique_ptr<Controller> controller,
               SystemOptions options)
    : model_(std::move(model)),
      controller_(controller ? std::move(controller) : std::make_unique<ZeroController>()),
      options_(options) {
  contacts_ = compile_contacts(model_, contacts);
  std::size_t rows = 2 * contacts_.size();
  for (const Contact& c : contacts_) rows += c.resists_rolling() ? 1 : 0;
  check_input(rows <= static_cast<std::size_t>(kMaxConstraints), "contacts", contacts_.size(),
              "at most " + std::to_string(kMaxConstraints) +
                  " constraint rows are supported (2 a contact, 3 a wheel with rolling "
                  "resistance)");
  std::vector<ContactMode> modes;
  for (const auto& c : contacts_) modes.push_back(c.spec.mode);
  initial_modes_ = ModeSet(modes);
  tolerances_ = ContactTolerances::for_body(model_.body_mass(), model_.gravity());
  for (const Contact& c : contacts_)
    has_compliant_ = has_compliant_ || c.spec.compliance.has_value();
  for (int i = 0; i < static_cast<int>(contacts_.size()); ++i) {
    const Contact& c = contacts_[static_cast<std::size_t>(i)];
    if (c.surface != 0) continue;
    auto foot =
        std::find_if(feet_.begin(), feet_.end(), [&c](const Foot& f) { return f.body == c.body; });
    if (foot == feet_.end()) foot = feet_.insert(feet_.end(), Foot{c.body, {}});
    foot->contacts.push_back(i);
  }
  std::erase_if(feet_, [](const Foot& f) { return f.contacts.size() < 2; });
  for (Foot& f : feet_) {
    const auto along = [this](int i) {
      const Contact& c = contacts_[static_cast<std::size_t>(i)];
      return c.tangent.dot(c.spec.base_point);
    };
    std::sort(f.contacts.begin(), f.contacts.end(),
              [&along](int a, int b) { return along(a) < along(b); });
  }
  num_controller_states_ = controller_->num_states();
  check_input(num_controller_states_ <= kMaxControllerStates, "controller", num_controller_states_,
              "at most " + std::to_string(kMaxControllerStates) + " filter states");
  signals_ = controller_->solved_signals();
  for (SolvedSignal& sig : signals_) {
    if (sig.kind != SolvedSignal::Kind::CentreOfPressure) {
      SEPDYN_DEMAND(sig.index >= 0 && sig.index < static_cast<int>(contacts_.size()));
      continue;
    }
    const auto foot = std::find_if(feet_.begin(), feet_.end(),
                                   [&sig](const Foot& f) { return f.body == sig.index; });
    check_input(foot != feet_.end(), "controller", model_.bodies()[sig.index].name + ".cop",
                "a centre of pressure is sensed on a foot: a body on two or more base contacts");
    sig.index = static_cast<int>(foot - feet_.begin());
  }
  total_cone_ = options_.friction_check == SystemOptions::FrictionCheck::Total &&
                model_.has_spin() && !contacts_.empty();
  check_input(std::isfinite(options_.baumgarte) && options_.baumgarte >= 0.0,
              "simulation.baumgarte", options_.baumgarte, "must be finite and >= 0 (1/s)");
  for (int k = 0; k < model_.num_coordinates(); ++k) {
    const Coordinate& c = model_.coordinates()[k];
    if (c.base < 0) {  // free
      dynamic_.push_back(k);
      continue;
    }
    const BaseCoordinate& b = model_.base_coordinates()[c.base];
    if (b.spec.mode == BaseMode::Prescribed) {
      prescribed_.push_back(&b);
    } else {
      dynamic_.push_back(k);
    }
  }
  const Eigen::MatrixXd& map = model_.actuator_map();
  for (Eigen::Index a = 0; a < map.cols(); ++a) {
    for (Eigen::Index k = 0; k < map.rows(); ++k) {
      if (map(k, a) != 0.0) {
        actuator_map_.push_back({static_cast<int>(k), static_cast<int>(a), map(k, a)});
      }
    }
  }
  const int nd = static_cast<int>(dynamic_.size());
  for (int k : dynamic_) {
    const Coordinate& c = model_.coordinates()[k];
    if (c.base < 0) continue;
    const BaseCoordinate& b = model_.base_coordinates()[c.base];
    if (b.spec.servo.gain > 0.0) {
      servos_.push_back({k, 2 * nd + static_cast<int>(servos_.size()), &b});
    } else if (b.spec.load != 0.0) {
      loaded_.push_back(k);
    }
  }
}

Eigen::VectorXd System::make_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const int n = model_.num_coordinates();
  check_input(q.size() == n, "initial.q", q.size(), "expected " + std::to_string(n) + " entries");
  check_input(qd.size() == n, "initial.qd", qd.size(),
              "expected " + std::to_string(n) + " entries");
  const int nd = static_cast<int>(dynamic_.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(state_size());
  for (int i = 0; i < nd; ++i) {
    x[i] = q[dynamic_[i]];
    x[nd + i] = qd[dynamic_[i]];
  }
  return x;
}

const ProfileSample* System::base_profiles_at(double t, Workspace& ws) const {
  ProfileSample* out = ws.profiles.data();  // sized by make_workspace
  if (ws.profiles_of == this && ws.profiles_time == t) return out;
  const std::size_t np = prescribed_.size();
  for (std::size_t i = 0; i < np; ++i) out[i] = prescribed_[i]->spec.profile.sample(t);
  for (std::size_t i = 0; i < servos_.size(); ++i)
    out[np + i] = servos_[i].base->spec.profile.sample(t);
  ws.profiles_time = t;
  ws.profiles_of = this;
  return out;
}

void System::expand(double t, const double* x, Workspace& ws) const {
  const int nd = static_cast<int>(dynamic_.size());
  double* q = ws.data.q.data();
  double* qd = ws.data.qd.data();
  for (int i = 0; i < nd; ++i) {
    q[dynamic_[i]] = x[i];
    qd[dynamic_[i]] = x[nd + i];
  }
  if (prescribed_.empty()) return;
  const ProfileSample* profiles = base_profiles_at(t, ws);
  for (std::size_t i = 0; i < prescribed_.size(); ++i) {
    const BaseCoordinate* b = prescribed_[i];
    q[b->index] = profiles[i].value;
    qd[b->index] = profiles[i].rate;
    ws.qdd_prescribed[b->index] = profiles[i].acceleration;
  }
}

bool System::derivative(
    double t, const double* x, double* xdot, Workspace& ws, bool with_account) const {
  const int nd = static_cast<int>(dynamic_.size());
  ++ws.evaluations;
  expand(t, x, ws);
  forward_kinematics(model_, ws.data);
  const ControlInput in{t, model_, ws.data, ws.past,
                        num_controller_states_ ? x + controller_offset() : nullptr};
  controller_->compute(in, ws.u);
  ws.u += ws.u_offset;
  // tau = actuator_map u over the map's non-zero entries (E of the hip torques has 6 of 18)
  ws.tau.setZero();
  for (const MapEntry& e : actuator_map_) ws.tau[e.coordinate] += e.gain * ws.u[e.actuator];
  // base servos: nu_2 = gain (kp e + ki int e + kd de/dt), e = target - coordinate
  const ProfileSample* servo_targets =
      servos_.empty() ? nullptr : base_profiles_at(t, ws) + prescribed_.size();
  for (const Servo& s : servos_) {
    const ProfileSample& target = servo_targets[&s - servos_.data()];
    const ServoSpec& g = s.base->spec.servo;
    const double e = target.value - ws.data.q[s.coordinate];
    const double ed = target.rate - ws.data.qd[s.coordinate];
    ws.servo[s.coordinate] =
        g.gain * (g.kp * e + g.ki * x[s.state] + g.kd * ed) + s.base->spec.load;
    if (s.base->spec.push_only) ws.servo[s.coordinate] = std::max(ws.servo[s.coordinate], 0.0);
    ws.tau[s.coordinate] += ws.servo[s.coordinate];
    xdot[s.state] = e;
  }
  for (const int k : loaded_) {
    ws.servo[k] = model_.base_coordinates()[model_.coordinates()[k].base].spec.load;
    ws.tau[k] += ws.servo[k];
  }
  if (has_compliant_) add_compliant_forces(ws);
  ws.status = constrained_dynamics(model_, ws.data, contacts_, ws.modes, applied_forces(ws),
                                   ws.qdd_prescribed, options_.baumgarte, ws.constrained);
  if (ws.status != SolveStatus::Ok) return false;
  if (has_compliant_) {
    // the solve knows no force of theirs; their records are the law's
    for (std::size_t c = 0; c < contacts_.size(); ++c) {
      if (contacts_[c].spec.compliance) {
        const ContactKinematics& k = ws.constrained.contacts[c];
        ws.constrained.contact_force[c] = contacts_[c].spec.compliance->force(
            k.gap, k.gap_rate, contacts_[c].spec.friction_kinetic);
      }
    }
  }
  bool ok = true;
  for (int i = 0; i < nd; ++i) {
    xdot[i] = x[nd + i];
    xdot[nd + i] = ws.constrained.qdd[dynamic_[i]];
    ok = ok && std::isfinite(xdot[nd + i]);
  }
  if (total_cone_) {
    out_of_plane_loads(model_, ws.data, contacts_, ws.modes, ws.constrained.contacts,
                       ws.constrained.qdd[model_.spin_index()], ws.out_of_plane);
  }
  if (num_controller_states_ > 0) {
    evaluate_signals(ws);
    double* rates = xdot + controller_offset();
    controller_->state_rates(in, ws.signals.data(), rates);
    for (int i = 0; i < num_controller_states_; ++i) ok = ok && std::isfinite(rates[i]);
  }
  if (options_.energy_accounting && with_account) account_rates(ws, xdot + account_offset());
  return ok;
}

double System::centre_of_pressure(const Workspace& ws, const Foot& foot) const {
  const ConstrainedData& cd = ws.constrained;
  double n = 0.0, moment = 0.0;
  for (int i : foot.contacts) {
    const auto c = static_cast<std::size_t>(i);
    if (ws.modes.mode[c] == ContactMode::Separated) continue;
    n += cd.contact_force[c][1];
    moment += cd.contact_force[c][1] *
              (contacts_[c].tangent.dot(contacts_[c].spec.base_point) + cd.contacts[c].along);
  }
  return n > 0.0 ? moment / n : std::nan("");
}

void System::evaluate_signals(Workspace& ws) const {
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    const SolvedSignal& sig = signals_[i];
    const auto c = static_cast<std::size_t>(sig.index);
    switch (sig.kind) {
      case SolvedSignal::Kind::Normal:
        ws.signals[i] = ws.constrained.contact_force[c][1];
        break;
      case SolvedSignal::Kind::Shear:
        ws.signals[i] = ws.constrained.contact_force[c][0];
        break;
      case SolvedSignal::Kind::CentreOfPressure:
        ws.signals[i] = centre_of_pressure(ws, feet_[c]);
        break;
    }
  }
}

bool System::start_controller_states(double t, double* x, Workspace& ws) const {
  if (num_controller_states_ == 0) return true;
  Eigen::VectorXd xdot(state_size());
  if (!derivative(t, x, xdot.data(), ws)) return false;
  controller_->initial_states(ControlInput{t, model_, ws.data, ws.past, x + controller_offset()},
                              ws.signals.data(), x + controller_offset());
  return true;
}

namespace {

// (J' lambda)_k: the contacts' generalised force on coordinate k, with the wheels' rolling
// resistance moments
double contact_force_on(const ConstrainedData& cd, const std::vector<Contact>& contacts, int k) {
  double f = 0.0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    f += cd.contacts[c].jacobian(0, k) * cd.contact_force[c][0] +
         cd.contacts[c].jacobian(1, k) * cd.contact_force[c][1];
    if (contacts[c].resists_rolling()) f += contacts[c].roll_jacobian[k] * cd.rolling_moment[c];
  }
  return f;
}

}  // namespace

void System::add_compliant_forces(Workspace& ws) const {
  ws.applied = ws.tau;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (!contacts_[c].spec.compliance) continue;
    ContactKinematics& k = ws.constrained.contacts[c];
    contact_kinematics(model_, ws.data, contacts_[c], k);
    const Vector2 f =
        contacts_[c].spec.compliance->force(k.gap, k.gap_rate, contacts_[c].spec.friction_kinetic);
    ws.applied.noalias() += k.jacobian.transpose() * f;
  }
}

double System::compliant_energy(const Workspace& ws) const {
  double energy = 0.0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (contacts_[c].spec.compliance)
      energy += contacts_[c].spec.compliance->elastic_energy(ws.constrained.contacts[c].gap);
  }
  return energy;
}

double System::drive_load(const Workspace& ws, int k) const {
  const BaseCoordinate& b = model_.base_coordinates()[model_.coordinates()[k].base];
  if (b.spec.mode == BaseMode::Dynamic) return ws.servo[k];
  const Data& d = ws.data;
  return d.mass_matrix.row(k).dot(ws.constrained.qdd) + d.bias[k] - ws.tau[k] -
         contact_force_on(ws.constrained, contacts_, k);
}

double System::body_reaction(const Workspace& ws, int k) const {
  const BaseCoordinateSpec& b = model_.base_coordinates()[model_.coordinates()[k].base].spec;
  return b.inertia * ws.constrained.qdd[k] + b.damping * ws.data.qd[k] +
         b.stiffness * ws.data.q[k] - drive_load(ws, k);
}

void System::account_rates(const Workspace& ws, double* rate) const {
  const VectorN& qd = ws.data.qd;
  double actuators = 0.0;
  for (const MapEntry& e : actuator_map_) actuators += e.gain * ws.u[e.actuator] * qd[e.coordinate];
  double drive = 0.0, damper = 0.0;
  if (model_.has_turning_frame()) {
    // the turning frame's inertial loads are the base's motion: their power goes with the drives'
    const double v = model_.turning_frame().speed;
    const double psid = model_.turning_frame().rate(ws.data.q);
    for (std::size_t b = 1; b < model_.bodies().size(); ++b) {
      const BodyKinematics& k = ws.data.bodies[b];
      drive -= model_.bodies()[b].mass * (v * psid - psid * psid * k.com.x()) * k.com_velocity.x();
    }
  }
  for (const BaseCoordinate& b : model_.base_coordinates()) {
    drive += drive_load(ws, b.index) * qd[b.index];
    damper -= b.spec.damping * qd[b.index] * qd[b.index];
  }
  double contact = 0.0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const ContactKinematics& k = ws.constrained.contacts[c];
    contact += ws.constrained.contact_force[c].dot(k.gap_rate) +
               ws.constrained.rolling_moment[c] * k.roll_rate;
    // a compliant contact's spring stores what it takes (its energy is in E): only the rest of
    // its force dissipates
    if (contacts_[c].spec.compliance)
      contact -= contacts_[c].spec.compliance->elastic_force(k.gap) * k.gap_rate[1];
  }
  rate[static_cast<int>(Account::ActuatorWork)] = actuators;
  rate[static_cast<int>(Account::DriveWork)] = drive;
  rate[static_cast<int>(Account::ContactWork)] = contact;
  rate[static_cast<int>(Account::DamperWork)] = damper;
  rate[static_cast<int>(Account::ImpactLoss)] = 0.0;
}

std::vector<double> System::input_breakpoints() const {
  std::vector<double> out = controller_->breakpoints();
  const auto add = [&out](const MotionProfile& p) {
    const std::vector<double> b = p.breakpoints();
    out.insert(out.end(), b.begin(), b.end());
  };
  for (const BaseCoordinate* b : prescribed_) add(b->spec.profile);
  for (const Servo& s : servos_) add(s.base->spec.profile);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace sepdyn
