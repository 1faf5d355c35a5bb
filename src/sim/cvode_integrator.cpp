// CVODE (SUNDIALS): Adams with fixed-point iteration, or BDF with Newton and a dense Jacobian.

#include "integrators.hpp"
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(const System& system, const IntegratorOptions& options)
      : context_(system), options_(options), n_(system.state_size()) {
    SEPDYN_DEMAND(SUNContext_Create(nullptr, &sun_) == 0);
    y_ = N_VNew_Serial(n_, sun_);
    N_VConst(0.0, y_);
    const bool bdf = options.kind == IntegratorKind::CvodeBdf;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sun_);
    SEPDYN_DEMAND(mem_ != nullptr);
    SEPDYN_DEMAND(CVodeInit(mem_, rhs, 0.0, y_) == CV_SUCCESS);
    CVodeSetUserData(mem_, &context_);
    CVodeSetErrHandlerFn(mem_, error_handler, &context_);
    CVodeSStolerances(mem_, options.relative_tolerance, options.absolute_tolerance);
    CVodeSetMaxNumSteps(mem_, options.max_steps);
    if (options.max_step > 0.0) CVodeSetMaxStep(mem_, options.max_step);
    if (bdf) {
      matrix_ = SUNDenseMatrix(n_, n_, sun_);
      linear_ = SUNLinSol_Dense(y_, matrix_, sun_);
      SEPDYN_DEMAND(CVodeSetLinearSolver(mem_, linear_, matrix_) == CV_SUCCESS);
    } else {
      nonlinear_ = SUNNonlinSol_FixedPoint(y_, 0, sun_);
      SEPDYN_DEMAND(CVodeSetNonlinearSolver(mem_, nonlinear_) == CV_SUCCESS);
    }
  }

  ~CvodeIntegrator() override {
    CVodeFree(&mem_);
    if (linear_) SUNLinSolFree(linear_);
    if (matrix_) SUNMatDestroy(matrix_);
    if (nonlinear_) SUNNonlinSolFree(nonlinear_);
    N_VDestroy(y_);
    SUNContext_Free(&sun_);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    SEPDYN_DEMAND(x0.size() == n_);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y_), n_) = x0;
    SEPDYN_DEMAND(CVodeReInit(mem_, t0, y_) == CV_SUCCESS);
    t_ = t0;
    context_.message.clear();
  }

  void advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    const int flag = CVode(mem_, t, y_, &t_, CV_NORMAL);
    if (flag < 0) {
      throw SimulationError("CVODE failed (flag " + std::to_string(flag) + ") " +
                                (context_.message.empty() ? "" : context_.message),
                            t_);
    }
    x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), n_);
  }

  IntegratorStats stats() const override {
    IntegratorStats s;
    CVodeGetNumSteps(mem_, &s.steps);
    CVodeGetNumRhsEvals(mem_, &s.rhs_evaluations);
    CVodeGetNumErrTestFails(mem_, &s.error_test_failures);
    return s;
  }

 private:
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    return evaluate_rhs(*static_cast<RhsContext*>(user), t, N_VGetArrayPointer(y),
                        N_VGetArrayPointer(ydot));
  }
  static void error_handler(int, const char* module, const char* function, char* msg, void* user) {
    record_solver_message(*static_cast<RhsContext*>(user), module, function, msg);
  }

  RhsContext context_;
  IntegratorOptions options_;
  sunindextype n_;
  SUNContext sun_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_ = nullptr;
  SUNNonlinearSolver nonlinear_ = nullptr;
  void* mem_ = nullptr;
  double t_ = 0.0;
};

}  // namespace

std::unique_ptr<Integrator> make_cvode(const System& system, const IntegratorOptions& options) {
  return std::make_unique<CvodeIntegrator>(system, options);
}

}  // namespace sepdyn::detail
