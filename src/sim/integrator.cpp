#include "sepdyn/sim/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "integrators.hpp"
#include "vector_ops.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::CvodeBdf:
      return "cvode-bdf";
    case IntegratorKind::CvodeAdams:
      return "cvode-adams";
    case IntegratorKind::ArkodeErk:
      return "arkode-erk";
    case IntegratorKind::Rk4:
      return "rk4";
    case IntegratorKind::OdeintDopri5:
      return "odeint-dopri5";
  }
  return "?";
}

namespace {
constexpr IntegratorKind kIntegrators[] = {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams,
                                           IntegratorKind::ArkodeErk, IntegratorKind::Rk4,
                                           IntegratorKind::OdeintDopri5};
}  // namespace

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (IntegratorKind k : kIntegrators) names.emplace_back(to_string(k));
  return names;
}

IntegratorKind integrator_from_string(const std::string& name, const std::string& field) {
  for (IntegratorKind k : kIntegrators) {
    if (name == to_string(k)) return k;
  }
  std::string names;
  for (const std::string& n : integrator_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError(detail::field_message(field, "'" + name + "'", "expected one of " + names));
}

const char* to_string(ErkMethod method) {
  switch (method) {
    case ErkMethod::Verner65:
      return "verner-6-5";
    case ErkMethod::DormandPrince54:
      return "dormand-prince-5-4";
    case ErkMethod::Fehlberg78:
      return "fehlberg-7-8";
  }
  return "?";
}

ErkMethod erk_method_from_string(const std::string& name, const std::string& field) {
  for (ErkMethod m : {ErkMethod::Verner65, ErkMethod::DormandPrince54, ErkMethod::Fehlberg78}) {
    if (name == to_string(m)) return m;
  }
  throw InputError(detail::field_message(
      field, "'" + name + "'", "expected one of verner-6-5, dormand-prince-5-4, fehlberg-7-8"));
}

const char* to_string(BdfJacobian jacobian) {
  return jacobian == BdfJacobian::UnitScaled ? "unit-scaled" : "cvode";
}

std::unique_ptr<Integrator> make_integrator(const System& system,
                                            const IntegratorOptions& options) {
  const auto& o = options;
  check_input(std::isfinite(o.relative_tolerance) && o.relative_tolerance > 0.0, "simulation.rtol",
              o.relative_tolerance, "must be finite and > 0");
  check_input(std::isfinite(o.absolute_tolerance) && o.absolute_tolerance > 0.0, "simulation.atol",
              o.absolute_tolerance, "must be finite and > 0");
  check_input(std::isfinite(o.max_step) && o.max_step >= 0.0, "simulation.max_step", o.max_step,
              "must be finite and >= 0 (0: no limit)");
  check_input(std::isfinite(o.fixed_step) && o.fixed_step > 0.0, "simulation.step", o.fixed_step,
              "must be finite and > 0 (s)");
  check_input(o.max_steps > 0, "simulation.max_steps", o.max_steps, "must be > 0");
  switch (options.kind) {
    case IntegratorKind::CvodeBdf:
    case IntegratorKind::CvodeAdams:
      return detail::make_cvode(system, options);
    case IntegratorKind::ArkodeErk:
      return detail::make_arkode(system, options);
    case IntegratorKind::Rk4:
      return detail::make_rk4(system, options);
    case IntegratorKind::OdeintDopri5:
      return detail::make_odeint(system, options);
  }
  SEPDYN_DEMAND(false);
  return nullptr;
}

namespace detail {

std::string describe_failure(const RhsContext& context, double t) {
  std::ostringstream out;
  out << "at t = " << t << " s: ";
  switch (context.workspace.status) {
    case SolveStatus::MassMatrixNotPositiveDefinite:
      out << "the mass matrix of the dynamic coordinates is not positive definite "
             "(a coordinate without inertia?)";
      break;
    case SolveStatus::ConstraintsSingular:
      out << "the contact constraints are singular (J M^-1 J^T not invertible: redundant "
             "contacts or a degenerate configuration)";
      break;
    case SolveStatus::Ok:
      out << "a non-finite acceleration or contact force (the state diverged)";
      break;
  }
  return out.str();
}

namespace {

// exactly the point (t2, x2), state size n
bool same_point(double t, const double* x, double t2, const double* x2, Eigen::Index n) {
  return t == t2 && std::equal(x, x + n, x2);
}

}  // namespace

bool RhsContext::holds(double t, const double* x) const {
  return holds_evaluation && same_point(t, x, evaluated_t, evaluated_x.data(), evaluated_x.size());
}

RecentDerivatives::RecentDerivatives(Eigen::Index state_size, Eigen::Index num_events)
    : x_(state_size, kSize), xdot_(state_size, kSize), events_(num_events, kSize) {}

int RecentDerivatives::find(double t, const double* x) const {
  const Eigen::Index n = x_.rows();
  for (int k = 0; k < count_; ++k) {
    if (same_point(t, x, t_[k], x_.col(k).data(), n)) return k;
  }
  return -1;
}

void RecentDerivatives::insert(double t,
                               const double* x,
                               const double* xdot,
                               const double* events) {
  t_[next_] = t;
  std::copy_n(x, x_.rows(), x_.col(next_).data());
  std::copy_n(xdot, xdot_.rows(), xdot_.col(next_).data());
  std::copy_n(events, events_.rows(), events_.col(next_).data());
  next_ = (next_ + 1) % kSize;
  count_ = std::min(count_ + 1, kSize);
}

bool evaluate_at(RhsContext& context, double t, const double* x, bool account) {
  const System& system = context.system;
  if (context.holds(t, x)) {
    if (account && !context.holds_account_rates && system.account_offset() >= 0) {
      system.account_rates(context.workspace, context.scratch.data() + system.account_offset());
      context.holds_account_rates = true;
    }
    return true;
  }
  context.holds_evaluation = false;
  if (!system.derivative(t, x, context.scratch.data(), context.workspace, account)) return false;
  context.holds_evaluation = true;
  context.holds_account_rates = account;
  context.evaluated_t = t;
  context.evaluated_x = Eigen::Map<const Eigen::VectorXd>(x, context.evaluated_x.size());
  return true;
}

int evaluate_events(RhsContext& context, double t, const double* x, double* g) {
  if (context.event_values.size() > 0 && !context.holds(t, x)) {
    if (const int k = context.recent.find(t, x); k >= 0) {
      std::copy_n(context.recent.events(k), context.event_values.size(), g);
      return 0;
    }
  }
  if (!evaluate_at(context, t, x, false)) {
    context.message = describe_failure(context, t);
    return -1;
  }
  context.system.events(context.workspace, g);
  return 0;
}

void record_solver_message(RhsContext& context,
                           const char* module,
                           const char* function,
                           const char* message) {
  const std::string text = std::string("(") + module + "." + function + ": " + message + ")";
  context.message = context.message.empty() ? text : context.message + " " + text;
}

int evaluate_rhs(RhsContext& context, double t, const double* x, double* xdot) {
  // a non-finite value in a trial step may be the step's fault; many within one output
  // interval are the model's (a solver would otherwise creep up to the bad time step by step)
  constexpr int kMaxRetries = 20;
  if (context.interrupt && context.interrupt->load(std::memory_order_relaxed)) {
    context.interrupted = true;
    return -1;  // unrecoverable: the solver returns at the last step it completed
  }
  if (context.remembers) {
    if (const int k = context.recent.find(t, x); k >= 0) {
      std::copy_n(context.recent.derivative(k), context.scratch.size(), xdot);
      return 0;
    }
  }
  if (evaluate_at(context, t, x)) {
    std::copy_n(context.scratch.data(), context.scratch.size(), xdot);
    if (context.remembers) {
      if (context.event_values.size() > 0)
        context.system.events(context.workspace, context.event_values.data());
      context.recent.insert(t, x, xdot, context.event_values.data());
    }
    return 0;
  }
  context.failed_at = t;
  context.message = describe_failure(context, t);
  const bool retry =
      context.workspace.status == SolveStatus::Ok && ++context.failures <= kMaxRetries;
  return retry ? 1 : -1;
}

bool crossed_from_above(const Eigen::VectorXd& before, const Eigen::VectorXd& after) {
  for (Eigen::Index i = 0; i < before.size(); ++i) {
    if (before[i] > 0.0 && after[i] <= 0.0) return true;
  }
  return false;
}

SimulationError too_much_work(
    const char* solver, long max_steps, double target, const std::string& message, double at) {
  return SimulationError(std::string(solver) + " failed: more than " + std::to_string(max_steps) +
                             " steps before t = " + std::to_string(target) +
                             " s (raise simulation.max_steps, or the problem is stiff: try "
                             "cvode-bdf) " +
                             message,
                         at);
}

SundialsIntegrator::SundialsIntegrator(const System& system, const IntegratorOptions& options)
    : context_(system, options.kind == IntegratorKind::ArkodeErk, options.interrupt),
      options_(options),
      n_(system.state_size()) {
  SEPDYN_DEMAND(SUNContext_Create(nullptr, &sun_) == 0);
  y_ = N_VNew_Serial(n_, sun_);
  // fused vector operations: one pass for what the solvers otherwise do in several calls
  // (their own bookkeeping is a third of a run at these sizes); the solvers' vectors are
  // clones of this one and inherit the setting
  N_VEnableFusedOps_Serial(y_, SUNTRUE);
  use_compiled_vector_ops(y_);
  N_VConst(0.0, y_);
  dky_ = N_VClone(y_);
  within_ = N_VClone(y_);
}

SundialsIntegrator::~SundialsIntegrator() {
  N_VDestroy(within_);
  N_VDestroy(dky_);
  N_VDestroy(y_);
  SUNContext_Free(&sun_);
}

void SundialsIntegrator::load(double t0, const Eigen::VectorXd& x0) {
  SEPDYN_DEMAND(x0.size() == n_);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y_), n_) = x0;
  t_ = stepped_to_ = t0;
  pending_flag_ = 0;
  context_.holds_evaluation = false;  // the modes may have changed
  context_.recent.clear();
  context_.message.clear();
  context_.failures = 0;
  context_.interrupted = false;
}

void SundialsIntegrator::finish(int flag,
                                const char* solver,
                                double target,
                                Eigen::VectorXd& x) const {
  // both solvers: -1 is "too much work" (CV_TOO_MUCH_WORK, ARK_TOO_MUCH_WORK)
  constexpr int kTooMuchWork = -1;
  if (flag < 0 && context_.interrupted) {
    throw SimulationError("interrupted at t = " + std::to_string(t_) + " s", t_);
  }
  if (flag == kTooMuchWork)
    throw too_much_work(solver, options_.max_steps, target, context_.message, t_);
  if (flag < 0) {
    throw SimulationError(
        std::string(solver) + " failed (flag " + std::to_string(flag) + ") " + context_.message,
        t_);
  }
  x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), n_);
}

int SundialsIntegrator::roots(double t, N_Vector y, double* g, void* user) {
  return evaluate_events(*static_cast<RhsContext*>(user), t, N_VGetArrayPointer(y), g);
}

int SundialsIntegrator::rhs(double t, N_Vector y, N_Vector ydot, void* user) {
  return evaluate_rhs(*static_cast<RhsContext*>(user), t, N_VGetArrayPointer(y),
                      N_VGetArrayPointer(ydot));
}

void SundialsIntegrator::error_handler(
    int code, const char* module, const char* function, char* msg, void* user) {
  if (code > 0) return;  // warnings (e.g. t + h == t) precede the error that matters
  record_solver_message(*static_cast<RhsContext*>(user), module, function, msg);
}

}  // namespace detail
}  // namespace sepdyn
