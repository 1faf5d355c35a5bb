#include "sepdyn/sim/integrator.hpp"

#include <cmath>
#include <sstream>

#include "integrators.hpp"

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
  }
  return "?";
}

IntegratorKind integrator_from_string(const std::string& name, const std::string& field) {
  for (IntegratorKind k : {IntegratorKind::CvodeBdf, IntegratorKind::CvodeAdams,
                           IntegratorKind::ArkodeErk, IntegratorKind::Rk4}) {
    if (name == to_string(k)) return k;
  }
  throw InputError(detail::field_message(
      field, "'" + name + "'", "expected one of cvode-bdf, cvode-adams, arkode-erk, rk4"));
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
  if (context.system.derivative(t, x, xdot, context.workspace)) return 0;
  context.failed_at = t;
  context.message = describe_failure(context, t);
  const bool retry =
      context.workspace.status == SolveStatus::Ok && ++context.failures <= kMaxRetries;
  return retry ? 1 : -1;
}

}  // namespace detail
}  // namespace sepdyn
