// CVODE (SUNDIALS): Adams with fixed-point iteration, or BDF with Newton and a dense Jacobian
// (CVODE's difference quotients, or difference_jacobian.hpp's; factored by Eigen, by blocks
// with sepdyn's own: dense_lu_solver.hpp).

#include "dense_lu_solver.hpp"
#include "difference_jacobian.hpp"
#include "integrators.hpp"
#include <cvode/cvode.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

class CvodeIntegrator final : public SundialsIntegrator {
 public:
  CvodeIntegrator(const System& system, const IntegratorOptions& options)
      : SundialsIntegrator(system, options) {
    const bool bdf = options.kind == IntegratorKind::CvodeBdf;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sun_);
    SEPDYN_DEMAND(mem_ != nullptr);
    SEPDYN_DEMAND(CVodeInit(mem_, rhs, 0.0, y_) == CV_SUCCESS);
    CVodeSetUserData(mem_, &context_);
    CVodeSetErrHandlerFn(mem_, error_handler, &context_);
    CVodeSStolerances(mem_, options.relative_tolerance, options.absolute_tolerance);
    CVodeSetMaxNumSteps(mem_, options.max_steps);
    if (options.max_step > 0.0) CVodeSetMaxStep(mem_, options.max_step);
    if (const int ne = system.num_events(); ne > 0) {
      SEPDYN_DEMAND(CVodeRootInit(mem_, ne, roots) == CV_SUCCESS);
      std::vector<int> falling(static_cast<std::size_t>(ne), -1);  // events cross from above
      CVodeSetRootDirection(mem_, falling.data());
      CVodeSetNoInactiveRootWarn(mem_);
    }
    if (bdf) {
      matrix_ = SUNDenseMatrix(n_, n_, sun_);
      // SUNLinSol_Dense, but optimised; with sepdyn's Jacobian (q' = qd exactly, the account's
      // columns zero) it factors only the rates' block
      const bool ours = options.jacobian == BdfJacobian::UnitScaled;
      StateStructure structure;
      if (ours) {
        structure.positions = static_cast<long>(system.dynamic_coordinates().size());
        structure.quadratures = system.account_offset() >= 0 ? kAccountEntries : 0;
      }
      linear_ = make_dense_lu_solver(n_, sun_, structure);
      SEPDYN_DEMAND(CVodeSetLinearSolver(mem_, linear_, matrix_) == CV_SUCCESS);
      if (ours) {
        // sepdyn's Jacobian, kept here; I - gamma J formed for the solver (dense_lu_solver.hpp)
        jacobian_ = SUNDenseMatrix(n_, n_, sun_);
        context_.kept_jacobian = jacobian_;
        context_.linear_solver = linear_;
        SEPDYN_DEMAND(CVodeSetLinSysFn(mem_, linear_system) == CV_SUCCESS);
      }
    } else {
      nonlinear_ = SUNNonlinSol_FixedPoint(y_, 0, sun_);
      SEPDYN_DEMAND(CVodeSetNonlinearSolver(mem_, nonlinear_) == CV_SUCCESS);
    }
  }

  ~CvodeIntegrator() override {
    CVodeFree(&mem_);
    if (linear_) SUNLinSolFree(linear_);
    if (matrix_) SUNMatDestroy(matrix_);
    if (jacobian_) SUNMatDestroy(jacobian_);
    if (nonlinear_) SUNNonlinSolFree(nonlinear_);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    done_ = stats();  // re-initialising clears the solver's own counters
    load(t0, x0);
    SEPDYN_DEMAND(CVodeReInit(mem_, t0, y_) == CV_SUCCESS);
  }

  AdvanceResult advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    const int flag = step_to(
        t, [this](double to) { return CVode(mem_, to, y_, &t_, CV_ONE_STEP); },
        [this](double at, int k, N_Vector v) { return CVodeGetDky(mem_, at, k, v); });
    finish(flag, "CVODE", t, x);
    if (flag == CV_ROOT_RETURN) CVodeGetRootInfo(mem_, context_.events.data());
    return {t_, flag == CV_ROOT_RETURN};
  }

  void set_stop_time(double t) override { SEPDYN_DEMAND(CVodeSetStopTime(mem_, t) == CV_SUCCESS); }

  IntegratorStats stats() const override {
    IntegratorStats s;
    long steps = 0, rhs = 0, fails = 0;
    CVodeGetNumSteps(mem_, &steps);
    CVodeGetNumRhsEvals(mem_, &rhs);
    CVodeGetNumErrTestFails(mem_, &fails);
    s.steps = done_.steps + steps;
    s.rhs_evaluations = done_.rhs_evaluations + rhs;
    s.error_test_failures = done_.error_test_failures + fails;
    return s;
  }

 private:
  // CVODE's linear system I - gamma J, J re-evaluated when CVODE asks (as its own function
  // would: !jok) and kept
  static int linear_system(double t,
                           N_Vector x,
                           N_Vector fx,
                           SUNMatrix A,
                           sunbooleantype jok,
                           sunbooleantype* jcur,
                           double gamma,
                           void* user,
                           N_Vector,
                           N_Vector,
                           N_Vector) {
    RhsContext& context = *static_cast<RhsContext*>(user);
    *jcur = jok ? SUNFALSE : SUNTRUE;
    if (!jok) {
      // (every entry written: no zeroing first)
      const int flag = difference_jacobian(context, t, N_VGetArrayPointer(x),
                                           N_VGetArrayPointer(fx), context.kept_jacobian);
      if (flag != 0) return flag;
    }
    form_linear_system(context.linear_solver, context.kept_jacobian, !jok, gamma, A);
    return 0;
  }
  SUNMatrix matrix_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver linear_ = nullptr;
  SUNNonlinearSolver nonlinear_ = nullptr;
  void* mem_ = nullptr;
  IntegratorStats done_;  // counters of the segments before the last reset
};

}  // namespace

std::unique_ptr<Integrator> make_cvode(const System& system, const IntegratorOptions& options) {
  return std::make_unique<CvodeIntegrator>(system, options);
}

}  // namespace sepdyn::detail
