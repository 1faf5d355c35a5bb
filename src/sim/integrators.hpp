#pragma once
// Private: the concrete integrators behind make_integrator().

#include <string>

#include "sepdyn/sim/integrator.hpp"

namespace sepdyn::detail {

/// The system and its scratch space, shared by the SUNDIALS callbacks.
struct RhsContext {
  RhsContext(const System& s) : system(s), workspace(s.model(), s.contacts().size()) {}
  const System& system;
  Workspace workspace;
  double failed_at = 0.0;
  std::string message;  // last solver or evaluation error
};

/// Message for a failed right-hand side, from the workspace status.
std::string describe_failure(const RhsContext& context, double t);

/// Appends a SUNDIALS error message to the context (the solvers' own messages are not printed).
void record_solver_message(RhsContext& context, const char* module, const char* function,
                           const char* message);

/// SUNDIALS right-hand side: 0 ok, 1 recoverable (non-finite), -1 unrecoverable.
int evaluate_rhs(RhsContext& context, double t, const double* x, double* xdot);

std::unique_ptr<Integrator> make_cvode(const System& system, const IntegratorOptions& options);
std::unique_ptr<Integrator> make_arkode(const System& system, const IntegratorOptions& options);
std::unique_ptr<Integrator> make_rk4(const System& system, const IntegratorOptions& options);

}  // namespace sepdyn::detail
