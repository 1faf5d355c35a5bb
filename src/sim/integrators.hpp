#pragma once
// Private: the concrete integrators behind make_integrator().

#include <algorithm>
#include <string>

#include <arkode/arkode_butcher.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/sim/integrator.hpp"
#include "sepdyn/sim/state_history.hpp"

namespace sepdyn::detail {

/// The last few right-hand sides the solver asked for, by (t, x), with the event functions there.
/// ARKODE's Hermite interpolant of degree 4 or 5 evaluates the right-hand side at interior points
/// of the step, and does so again for each output time and each root check in that step
/// (measured: 8 evaluations per output with Verner 6(5)); these repeats are answered from here.
/// So are the event checks at the end of a step, whose point is its last stage's
/// (vector_ops.cpp, linear_combination).
class RecentDerivatives {
 public:
  RecentDerivatives(Eigen::Index state_size, Eigen::Index num_events);
  /// The entry held for exactly (t, x), or -1.
  int find(double t, const double* x) const;
  const double* derivative(int entry) const { return xdot_.col(entry).data(); }
  const double* events(int entry) const { return events_.col(entry).data(); }
  void insert(double t, const double* x, const double* xdot, const double* events);
  void clear() { count_ = 0; }

 private:
  static constexpr int kSize = 4;
  double t_[kSize] = {};
  Eigen::MatrixXd x_, xdot_, events_;  // one column per entry
  int count_ = 0, next_ = 0;
};

/// The system and its scratch space, shared by the SUNDIALS callbacks.
struct RhsContext {
  /// remember: keep the last few right-hand sides, with the event functions there (ARKODE,
  /// whose interpolant asks for its interior points again and whose event check at a step's end
  /// is the point of the step's last stage). CVODE's points hardly repeat (34 of about 5 000 in
  /// examples/bodies/stack.yaml, none in paper case 1), so it keeps none and pays for neither
  /// the copies nor the look-ups.
  RhsContext(const System& s, bool remember, const std::atomic<bool>* interrupt_flag)
      : system(s),
        remembers(remember),
        interrupt(interrupt_flag),
        workspace(s.make_workspace()),
        scratch(s.state_size()),
        evaluated_x(s.state_size()),
        event_values(remember ? s.num_events() : 0),
        recent(s.state_size(), event_values.size()),
        events(static_cast<std::size_t>(s.num_events()), 0) {}
  const System& system;
  const bool remembers;                // `recent` is kept
  const std::atomic<bool>* interrupt;  // IntegratorOptions::interrupt
  bool interrupted = false;            // a right-hand side refused because it was set
  Workspace workspace;
  Eigen::VectorXd scratch;  // xdot of the last evaluation
  // (t, x) of the last successful evaluation: a point evaluated again (the event functions at a
  // step's end and then a sample there; RK4's first stage after the events at the step's end)
  // is not evaluated twice. Cleared whenever the modes may change (reset).
  bool holds_evaluation = false;
  bool holds_account_rates = false;  // scratch has the account's rates (evaluate_at's `account`)
  double evaluated_t = 0.0;
  Eigen::VectorXd evaluated_x;
  Eigen::VectorXd event_values;  // the last evaluation's event functions, for `recent` (or empty)
  RecentDerivatives recent;      // earlier points, for the solver's right-hand-side and event calls
  bool holds(double t, const double* x) const;
  std::vector<int> events;  // roots found at the last event
  double failed_at = 0.0;
  int failures = 0;     // non-finite evaluations since the last output (reset by advance())
  std::string message;  // last solver or evaluation error
  // CVODE BDF with sepdyn's Jacobian: the matrix its linear-system function keeps J in, and the
  // linear solver it forms I - gamma J for (cvode_integrator.cpp)
  SUNMatrix kept_jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
};

/// Evaluates the system at (t, x) into context.workspace and context.scratch, unless that is
/// the point it holds. False if the evaluation failed (context.workspace.status says why).
/// Without `account` the scratch may lack the account's rates (the event functions do not read
/// them); a later call at the point that asks for them adds them from the workspace.
bool evaluate_at(RhsContext& context, double t, const double* x, bool account = true);

/// Message for a failed right-hand side, from the workspace status.
std::string describe_failure(const RhsContext& context, double t);

/// Appends a SUNDIALS error message to the context (the solvers' own messages are not printed).
void record_solver_message(RhsContext& context,
                           const char* module,
                           const char* function,
                           const char* message);

/// Event functions at (t, x) into g (dim system.num_events()); -1 if they cannot be evaluated.
int evaluate_events(RhsContext& context, double t, const double* x, double* g);

/// An event function that crossed zero from above between two checks (CVODE's root direction),
/// as the integrators written in sepdyn (RK4, Odeint's) detect them.
bool crossed_from_above(const Eigen::VectorXd& before, const Eigen::VectorXd& after);

/// The integrator's failure for more than `max_steps` steps before the output time `target`.
SimulationError too_much_work(
    const char* solver, long max_steps, double target, const std::string& message, double at);

/// What the integrators written in sepdyn (RK4, Odeint's) share: their context, its answers, and
/// their own counters.
class ContextIntegrator : public Integrator {
 public:
  const std::vector<int>& events_found() const override { return context_.events; }
  Workspace& workspace() override { return context_.workspace; }
  const Workspace* evaluation_at(double t, const Eigen::VectorXd& x) const override {
    return context_.holds(t, x.data()) ? &context_.workspace : nullptr;
  }
  IntegratorStats stats() const override { return stats_; }

 protected:
  ContextIntegrator(const System& system, const std::atomic<bool>* interrupt)
      : context_(system, false, interrupt) {}
  RhsContext context_;
  IntegratorStats stats_;
};

/// SUNDIALS right-hand side: 0 ok, 1 recoverable (a non-finite value: the solver retries with a
/// smaller step), -1 unrecoverable (a singular solve, or non-finite values that keep coming
/// back within one output interval: the model's fault, not the step's).
int evaluate_rhs(RhsContext& context, double t, const double* x, double* xdot);

/// What the SUNDIALS integrators share: the context, the state vector, the callbacks, and turning
/// a solver flag into a SimulationError.
class SundialsIntegrator : public Integrator {
 protected:
  SundialsIntegrator(const System& system, const IntegratorOptions& options);
  ~SundialsIntegrator() override;
  /// Copies x0 into the solver's vector and clears the last error.
  void load(double t0, const Eigen::VectorXd& x0);
  /// Throws SimulationError naming `solver` if `flag` < 0 (for too many steps, naming the
  /// output time `target` and the setting), else copies the state out.
  void finish(int flag, const char* solver, double target, Eigen::VectorXd& x) const;
  static int rhs(double t, N_Vector y, N_Vector ydot, void* user);
  static int roots(double t, N_Vector y, double* g, void* user);
  const std::vector<int>& events_found() const override { return context_.events; }
  Workspace& workspace() override { return context_.workspace; }
  const Workspace* evaluation_at(double t, const Eigen::VectorXd& x) const override {
    return context_.holds(t, x.data()) ? &context_.workspace : nullptr;
  }
  static void error_handler(
      int code, const char* module, const char* function, char* msg, void* user);
  /// Steps towards `t` one step at a time and interpolates to t. The solver is never asked to
  /// stop at an output time itself: CV_NORMAL (ARK_NORMAL) would re-enter it, interpolate twice
  /// and check the event functions there at every output (measured: 8 % of paper case 1 with
  /// BDF, 17 % with ARKODE; bench/RESULTS.md, session 22), while the events are watched over the
  /// step either way. With a history (Integrator::record_steps) each step is recorded.
  /// `step(t)` takes one step (setting t_ and y_) and returns the solver's flag; `dky(t, k, v)`
  /// writes the k-th derivative of the solver's interpolant at t into v. Returns the last flag
  /// (-1 after max_steps steps: too much work).
  template <typename Step, typename Dky>
  int step_to(double t, Step&& step, Dky&& dky);

  RhsContext context_;
  IntegratorOptions options_;
  sunindextype n_;
  SUNContext sun_ = nullptr;
  N_Vector y_ = nullptr;
  static constexpr int kHistoryPointsPerStep = 4;
  N_Vector dky_ = nullptr;     // the interpolant's derivative, for the history
  N_Vector within_ = nullptr;  // the interpolant within a step, for the history
  double t_ = 0.0;
  double stepped_to_ = 0.0;  // step_to: the last step's end
  // step_to: a step that stopped past the output time at a root or the stop time
  // returns at the output time first; its flag waits here for the next call
  int pending_flag_ = 0;
  double pending_time_ = 0.0;
};

template <typename Step, typename Dky>
int SundialsIntegrator::step_to(double t, Step&& step, Dky&& dky) {
  constexpr int kIllegalInput = -22;  // CV_ILL_INPUT, ARK_ILL_INPUT
  constexpr int kStopTimeReturn = 1;  // CV_TSTOP_RETURN, ARK_TSTOP_RETURN
  if (pending_flag_ > 0) {
    // the last step stopped at a root beyond the last output: report it once the output time
    // reaches it; no step is taken in between, so the interpolant holds
    const double at = std::min(t, pending_time_);
    if (dky(at, 0, y_) < 0) return kIllegalInput;
    t_ = at;
    if (t < pending_time_) return 0;
    const int flag = pending_flag_;
    pending_flag_ = 0;
    return flag;
  }
  for (long k = 0; k <= options_.max_steps; ++k) {
    if (stepped_to_ >= t) {  // the last step reached past t: interpolate back
      if (dky(t, 0, y_) < 0) return kIllegalInput;
      t_ = t;
      return 0;
    }
    if (k == options_.max_steps) break;
    const int flag = step(t);
    if (flag < 0) return flag;
    // x and x' within the step and at its end from the solver's own interpolant (no
    // evaluation): the history's cubics then span a quarter step each, and their error is
    // 256 times below one over the whole step
    for (int p = 1; history_ != nullptr && p <= kHistoryPointsPerStep; ++p) {
      const double at = p == kHistoryPointsPerStep
                            ? t_
                            : stepped_to_ + (t_ - stepped_to_) * p / kHistoryPointsPerStep;
      if (dky(at, 0, within_) < 0 || dky(at, 1, dky_) < 0) return kIllegalInput;
      history_->record(at, N_VGetArrayPointer(within_), N_VGetArrayPointer(dky_));
    }
    stepped_to_ = t_;
    if (flag > 0 && t_ > t) {
      // a root past the output time: that first, the root at the next call. Not so the stop
      // time just past it (a breakpoint within rounding of it: 3 x 0.2 is 0.6000000000000001):
      // nothing happens there, and held back it would answer the next output with this state
      if (flag != kStopTimeReturn) {
        pending_flag_ = flag;
        pending_time_ = t_;
      }
      if (dky(t, 0, y_) < 0) return kIllegalInput;
      t_ = t;
      return 0;
    }
    if (flag > 0) return flag;  // a root or the stop time: y_ is there
  }
  return -1;  // both solvers' "too much work"
}

/// The table as ERKStep runs it correctly. SUNDIALS 6.4's ERKStep takes the last stage's
/// right-hand side as the next step's first whenever the last node c_s is 1, which is right only
/// for a "first same as last" table (last row of A = b). A table with c_s = 1 that is not FSAL
/// (Verner 6(5), Fehlberg 7(8), ...) then drops to order 3. Such a table gets one more stage,
/// f(t + h, y_new) with zero weights: it is the next step's first stage, so a step still costs
/// s evaluations, and each method keeps its order (tests/sim/erk_order_test.cpp). The caller
/// frees the result.
ARKodeButcherTable first_same_as_last(ARKodeButcherTable table);

std::unique_ptr<Integrator> make_cvode(const System& system, const IntegratorOptions& options);
std::unique_ptr<Integrator> make_arkode(const System& system, const IntegratorOptions& options);
std::unique_ptr<Integrator> make_rk4(const System& system, const IntegratorOptions& options);
std::unique_ptr<Integrator> make_odeint(const System& system, const IntegratorOptions& options);

}  // namespace sepdyn::detail
