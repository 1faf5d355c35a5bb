#pragma once
/// \file
/// The simulated system: a model, its contacts, a controller, and the base's servos, seen as the
/// first-order ODE x' = f(t, x) that the integrators solve.
///
/// State layout: x = [q_d, qd_d, z, w, a] where q_d are the dynamic coordinates (the body's and
/// any dynamic base coordinate, in model order), z the error integrals of the base servos (one
/// per dynamic base coordinate with a servo), w the controller's own states (its filters:
/// Controller::num_states) and a the work-energy account. Prescribed base coordinates are not
/// in x: they come from their profiles at time t.

#include <memory>
#include <string>
#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"
#include "sepdyn/contact/mode_checks.hpp"
#include "sepdyn/contact/out_of_plane.hpp"
#include "sepdyn/control/controller.hpp"
#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

/// Settings of the system's evaluation.
struct SystemOptions {
  /// Baumgarte rate alpha (1/s) of the constraint drift stabilisation; 0 disables it.
  double baumgarte = 10.0;
  /// Integrate the work-energy account alongside the motion (the Accounting states): the work
  /// of the actuators and of the base's drives, the contacts' and the base dampers' dissipation
  /// and the impacts' losses. They feed nothing back, and the solvers' error control leaves them
  /// out, so a run takes the same steps with or without them.
  bool energy_accounting = false;
  /// What a stuck contact's friction cone holds on a spinning base: its in-plane shear alone
  /// (the paper's reading), or the resultant of the in-plane shear and its share of the
  /// out-of-plane load (contact/out_of_plane.hpp). With Total, the cone is reached when the
  /// in-plane shear meets sqrt((mu_s N)^2 - lateral^2); a contact that would slip with a lateral
  /// share stops the run (a planar model cannot slide out of its plane).
  enum class FrictionCheck { InPlane, Total } friction_check = FrictionCheck::InPlane;
  /// Signals of time recorded as columns of their own, after every other: the sea's elevation
  /// and slope under a float (`wave.elevation`, `wave.slope`). They feed nothing back.
  struct Signal {
    std::string name, unit;
    MotionProfile profile;
  };
  std::vector<Signal> recorded;
};

/// The work-energy account's entries in the state, after the servo integrals (with
/// SystemOptions::energy_accounting), each J from the start:
enum class Account {
  ActuatorWork,  ///< int qd' S u dt: the actuators' work
  DriveWork,     ///< int of each base drive's load times its rate (prescribed or servo), and
                 ///< the drives' impulsive work at impacts
  ContactWork,   ///< int sum_c lambda_c . gdot_c dt: friction's (and drift's) work, <= 0
  DamperWork,    ///< -int c qd^2 dt over the base coordinates' dampers, <= 0
  ImpactLoss,    ///< the impacts' dissipation (Kelvin), summed, >= 0
};
inline constexpr int kAccountEntries = 5;
/// The most states a controller may integrate (its filters).
inline constexpr int kMaxControllerStates = kMaxCoordinates;
/// The longest state vector: coordinates, rates, servo integrals, controller states, account.
inline constexpr int kMaxStateSize = 3 * kMaxCoordinates + kMaxControllerStates + kAccountEntries;

/// Scratch space of one evaluation; one per thread.
struct Workspace {
  explicit Workspace(const Model& model, std::size_t num_contacts);
  Data data;  ///< data.q, data.qd: the full coordinates and rates (from expand())
  ConstrainedData constrained;
  VectorN qdd_prescribed, tau;
  VectorN servo;  ///< each servo's generalised force, on its coordinate (0 elsewhere)
  /// tau plus the compliant contacts' generalised forces (with compliant contacts only)
  VectorN applied;
  /// The out-of-plane loads, with SystemOptions::FrictionCheck::Total on a spinning base.
  OutOfPlaneLoads out_of_plane;
  VectorU u;
  /// Added to the controller's inputs (zero unless set): for linearising with respect to them.
  VectorU u_offset;
  ModeSet modes;  ///< the contacts' current modes (set by the simulation at events)
  /// The coordinates' past, for a delayed controller (ControlInput::past); null: the present.
  const DelayedCoordinates* past = nullptr;
  /// The controller's solved signals (Controller::solved_signals) at the last evaluation.
  std::vector<double> signals;
  SolveStatus status = SolveStatus::Ok;
  long evaluations = 0;  ///< System::derivative calls made on this workspace
  /// The prescribed and then the servoed base profiles at `profiles_time`, sampled by
  /// `profiles_of` (System::base_profiles_at). A solver evaluates one time over and over (each
  /// Newton iteration, each difference-Jacobian column, the event check at a step's end), and a
  /// sea's profile is hundreds of harmonics: each time is sampled once.
  std::vector<ProfileSample> profiles;
  double profiles_time = 0.0;
  const void* profiles_of = nullptr;
};

/// What an event function watches. Each contact has kEventsPerContact functions; an event is a
/// function crossing zero from above (CVODE/ARKODE root finding, direction -1).
enum class EventKind {
  None,
  LiftOff,    ///< stuck or sliding: the normal force reaches 0
  SlipOnset,  ///< stuck: the tangential force reaches the friction cone, mu_s lambda_n -+ lambda_t
  Stick,      ///< sliding: the slip speed reaches 0
  Touchdown,  ///< separated: the normal gap reaches 0
  OffEdge,    ///< sliding: the contact point reaches an end of a finite surface
  /// sliding: the slip velocity turns against the slip direction and the contact slides the
  /// other way (found by the Stick function, recorded from the mode change)
  SlipReversal,
  /// an impact that held no contact: the contact took an impulse and left at once (or an
  /// active contact took one from another's touchdown and kept its mode)
  Impact,
  /// a held wheel: the moment that holds it reaches its rolling resistance, c_rr R lambda_n
  RollOnset,
  /// a rolling wheel: its rotation against the surface reaches 0 (then held, or turning back)
  RollStop,
};
/// Slots 0-2 the mode's own (lift-off, slip or stick, off-edge), 3-4 a touching wheel's roll.
inline constexpr int kEventsPerContact = 5;
const char* to_string(EventKind kind);

class System {
 public:
  /// Takes ownership of the controller (nullptr: no control). Throws InputError for bad contacts.
  System(Model model,
         std::vector<ContactSpec> contacts,
         std::unique_ptr<Controller> controller,
         SystemOptions options = {});

  const Model& model() const { return model_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  /// A workspace for this system, its contacts in their initial modes.
  Workspace make_workspace() const;
  /// The contacts' modes at the start (from their specs).
  const ModeSet& initial_modes() const { return initial_modes_; }
  /// Number of event functions (kEventsPerContact per contact; 0 without unilateral contacts).
  int num_events() const;
  /// What event function i watches for the given modes (None for an unused slot).
  EventKind event_kind(const ModeSet& modes, int i) const;
  /// The event functions after derivative() on `ws` (at ws.modes). Allocation-free.
  void events(const Workspace& ws, double* g) const;
  const Controller& controller() const { return *controller_; }
  const SystemOptions& options() const { return options_; }
  /// Each contact's lateral load for its friction cone at ws's last evaluation, or nullptr when
  /// the cones hold the in-plane shear alone.
  const double* cone_lateral(const Workspace& ws) const {
    return total_cone_ ? ws.out_of_plane.lateral.data() : nullptr;
  }
  /// The generalised forces Eq. 8 is solved with: tau, plus the compliant contacts' forces.
  const VectorN& applied_forces(const Workspace& ws) const {
    return has_compliant_ ? ws.applied : ws.tau;
  }
  /// The elastic energy the compliant contacts store at ws's last evaluation, J.
  double compliant_energy(const Workspace& ws) const;
  /// The bounds of the contact-mode decisions, scaled to the model's weight.
  const ContactTolerances& tolerances() const { return tolerances_; }
  /// A body that stands on the base with two or more contacts (a foot's heel and toe): its
  /// contacts' indices, in order along the surface's tangent.
  struct Foot {
    int body = 0;
    std::vector<int> contacts;
  };
  const std::vector<Foot>& feet() const { return feet_; }
  /// The times (s, sorted, each once) where an input of time starts or stops moving: the
  /// profiles of the prescribed base coordinates and the servos' targets, and the controller's
  /// (MotionProfile::breakpoints, Controller::breakpoints). A run lands on each.
  std::vector<double> input_breakpoints() const;
  /// Indices in q of the integrated (dynamic) coordinates.
  const std::vector<int>& dynamic_coordinates() const { return dynamic_; }
  int num_servo_states() const { return static_cast<int>(servos_.size()); }
  /// The controller's own states (Controller::num_states), and where they start in x.
  int num_controller_states() const { return num_controller_states_; }
  int controller_offset() const {
    return 2 * static_cast<int>(dynamic_.size()) + num_servo_states();
  }
  /// Index in x of the work-energy account's first entry (Account), or -1 without one.
  int account_offset() const {
    return options_.energy_accounting ? controller_offset() + num_controller_states_ : -1;
  }
  int state_size() const {
    return controller_offset() + num_controller_states_ +
           (options_.energy_accounting ? kAccountEntries : 0);
  }
  /// A foot's centre of pressure along the base's surface at ws's last evaluation, m (NaN
  /// while unloaded).
  double centre_of_pressure(const Workspace& ws, const Foot& foot) const;
  /// Sets the controller's states in x to their values at the start (Controller::
  /// initial_states: a sense of force settled on its signal), from an evaluation at (t, x).
  /// Returns false if the dynamics cannot be evaluated there.
  bool start_controller_states(double t, double* x, Workspace& ws) const;

  /// The generalised force base coordinate k's drive supplies at ws's last evaluation (N or
  /// N m): for a prescribed coordinate the load that holds its motion,
  /// (M qdd + h - tau - J' lambda)_k; for a dynamic one its servo's output.
  double drive_load(const Workspace& ws, int k) const;
  /// The body's load on base coordinate k, the generalised force it exerts on the base: what
  /// the coordinate's own inertia, damper and spring take less what its drive supplies,
  /// (I qdd + c qd + s q)_k - drive.
  double body_reaction(const Workspace& ws, int k) const;
  /// The account's rates (Account order) at ws's last evaluation, into rate[0..4].
  void account_rates(const Workspace& ws, double* rate) const;

  /// State vector from full coordinates and rates (prescribed entries are ignored; servo
  /// integrals start at 0).
  Eigen::VectorXd make_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  /// Full q, qd into ws.data (prescribed coordinates from their profiles) and the prescribed
  /// accelerations.
  void expand(double t, const double* x, Workspace& ws) const;

  /// x' = f(t, x). Returns false if the evaluation failed (status in ws.status) or produced a
  /// non-finite value. Allocation-free. Without `with_account` the account's entries of xdot are
  /// not written (account_rates gives them from ws later): a sample or an event check reads the
  /// evaluation's forces, not the account's rates.
  bool derivative(
      double t, const double* x, double* xdot, Workspace& ws, bool with_account = true) const;

 private:
  void add_compliant_forces(Workspace& ws) const;
  struct Servo {
    int coordinate;  // index in q
    int state;       // index of its integral in x
    const BaseCoordinate* base;
  };
  Model model_;
  std::vector<Contact> contacts_;
  ModeSet initial_modes_;
  std::unique_ptr<Controller> controller_;
  SystemOptions options_;
  ContactTolerances tolerances_;
  bool total_cone_ = false;  // friction_check Total on a spinning base
  bool has_compliant_ = false;
  std::vector<Foot> feet_;
  std::vector<int> dynamic_;
  std::vector<const BaseCoordinate*> prescribed_;
  std::vector<Servo> servos_;
  /// ws.profiles at t: prescribed_'s profiles, then servos_'s (Workspace::profiles)
  const ProfileSample* base_profiles_at(double t, Workspace& ws) const;
  std::vector<int> loaded_;  // dynamic coordinates with a constant load and no servo
  int num_controller_states_ = 0;
  std::vector<SolvedSignal> signals_;  // the controller's, a CentreOfPressure's index a foot's
  void evaluate_signals(Workspace& ws) const;
  struct MapEntry {
    int coordinate, actuator;
    double gain;
  };
  std::vector<MapEntry> actuator_map_;  // the non-zero entries of model.actuator_map()
};

}  // namespace sepdyn
