#pragma once
/// \file
/// Time integrators of a System: SUNDIALS CVODE (Adams for non-stiff, BDF for stiff problems,
/// adaptive), SUNDIALS ARKODE explicit Runge-Kutta (Verner 6(5), Dormand-Prince 5(4) or
/// Fehlberg 7(8), adaptive), and a fixed-step RK4
/// for sweeps where a fixed cost per run matters more than adaptivity.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sepdyn/sim/system.hpp"

namespace sepdyn {

/// The integration method.
enum class IntegratorKind {
  CvodeBdf,      ///< CVODE, BDF orders 1-5, Newton iteration with a dense Jacobian (stiff)
  CvodeAdams,    ///< CVODE, Adams-Moulton orders 1-12, fixed-point iteration (non-stiff)
  ArkodeErk,     ///< ARKODE ERKStep, an explicit embedded pair (ErkMethod; non-stiff)
  Rk4,           ///< classical fixed-step Runge-Kutta 4
  OdeintDopri5,  ///< Boost.Odeint's Dormand-Prince 5(4) with dense output (non-stiff; no delays)
};

/// The Butcher table of ArkodeErk (all SUNDIALS' own, run at their order: docs/simulation.md).
enum class ErkMethod {
  Verner65,         ///< Verner 8-stage 6(5): fewest steps at tight tolerances
  DormandPrince54,  ///< Dormand-Prince 7-stage 5(4), FSAL: cheapest dense output
  Fehlberg78,       ///< Fehlberg 13-stage 7(8): largest steps, but its dense output (a
                    ///< degree-5 Hermite interpolant) limits what samples between steps reach
};

/// Name used in scenario files and summaries: cvode-bdf, cvode-adams, arkode-erk, rk4,
/// odeint-dopri5.
const char* to_string(IntegratorKind kind);
/// Parses a name; throws InputError naming `field` for an unknown one.
IntegratorKind integrator_from_string(const std::string& name, const std::string& field);
/// Every integrator's name, in IntegratorKind's order (the scenario reader's choices).
std::vector<std::string> integrator_names();

/// Name used in scenario files: verner-6-5, dormand-prince-5-4, fehlberg-7-8.
const char* to_string(ErkMethod method);
/// Parses a name; throws InputError naming `field` for an unknown one.
ErkMethod erk_method_from_string(const std::string& name, const std::string& field);

/// CvodeBdf's difference-quotient Jacobian, for its Newton iteration (docs/simulation.md).
enum class BdfJacobian {
  Cvode,       ///< CVODE's own: increments max(sqrt(eps) |x_j|, minInc / ewt_j)
  UnitScaled,  ///< increments sqrt(eps) max(|x_j|, 1), the work-energy account's columns zero
};
/// Name used in scenario files: cvode, unit-scaled.
const char* to_string(BdfJacobian jacobian);

/// Integrator settings.
struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::CvodeBdf;
  double relative_tolerance = 1e-8;   ///< adaptive methods
  double absolute_tolerance = 1e-10;  ///< adaptive methods
  double max_step = 0.0;              ///< adaptive methods; 0: no limit, s
  double fixed_step = 1e-3;           ///< RK4 step (shortened to land on output times), s
  long max_steps = 100000;            ///< adaptive methods: steps allowed between two outputs
  ErkMethod erk_method = ErkMethod::Verner65;      ///< ArkodeErk's table
  BdfJacobian jacobian = BdfJacobian::UnitScaled;  ///< CvodeBdf's Jacobian
  /// When set and true (a signal handler's flag), the next right-hand side fails and advance()
  /// throws SimulationError("interrupted at t = ..."), at the last step the solver completed.
  const std::atomic<bool>* interrupt = nullptr;
  bool operator==(const IntegratorOptions&) const = default;
};

/// Counters: Integrator::stats() counts from when the integrator was made, a SimulationResult's
/// from its run's start.
struct IntegratorStats {
  long steps = 0;
  /// The solver's own count of its right-hand-side calls. CVODE's leaves out its event checks;
  /// ARKODE's includes the calls that sepdyn answers from its recent evaluations.
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  /// Evaluations of the model (System::derivative) actually made, whoever asked: the solver's
  /// right-hand sides, its event checks, the samples, the mode switches. The measure of work
  /// to compare between integrators. Filled by simulate() (0 from Integrator::stats(): the
  /// count is the workspaces', Workspace::evaluations).
  long model_evaluations = 0;
};

/// Where advance() stopped.
struct AdvanceResult {
  double time = 0.0;   ///< the time reached: the target, or the event's time
  bool event = false;  ///< an event function crossed zero (see events_found())
};

/// An integrator bound to one System. Not thread-safe; make one per thread.
///
/// With unilateral contacts the system's event functions are located by root finding (CVODE
/// and ARKODE's own; RK4 by bisection on re-taken steps), so an event's time does not depend on
/// the output interval or the step size.
class StateHistory;

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Records the end of every step into `history` (delayed feedback; null: none). The
  /// adaptive methods then step one at a time, as a delay-differential equation needs.
  void record_steps(StateHistory* history) { history_ = history; }
  /// Never steps past `t` (a discontinuity a delay carries forward) until set again, to a later
  /// time. RK4 lands on every target and needs none.
  virtual void set_stop_time(double t) { (void)t; }
  /// Starts (again) at (t0, x0): at the start, and after every event.
  virtual void reset(double t0, const Eigen::VectorXd& x0) = 0;
  /// Advances to `t` (> current time) or to the first event before it, and writes x there;
  /// adaptive methods step past `t` and interpolate. Throws SimulationError (with the time
  /// reached) on failure.
  virtual AdvanceResult advance(double t, Eigen::VectorXd& x) = 0;
  /// For the last event: +-1 for each event function that crossed zero, else 0.
  virtual const std::vector<int>& events_found() const = 0;
  /// The workspace the integrator evaluates in; its `modes` are the contact modes integrated.
  virtual Workspace& workspace() = 0;
  /// The workspace if its last evaluation was at exactly (t, x) (and the current modes), else
  /// null: a sample at a point the integrator has just evaluated need not evaluate it again.
  virtual const Workspace* evaluation_at(double t, const Eigen::VectorXd& x) const = 0;
  virtual IntegratorStats stats() const = 0;
  /// Whether reset() leaves it as a new integrator would be (so that a Simulator may keep it
  /// for the next run): every step, evaluation and counter the same.
  virtual bool resets_as_new() const { return true; }

 protected:
  StateHistory* history_ = nullptr;
};

/// Makes an integrator for `system`; validates the options (InputError naming the field).
std::unique_ptr<Integrator> make_integrator(const System& system, const IntegratorOptions& options);

}  // namespace sepdyn
