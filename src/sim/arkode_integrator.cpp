// ARKODE ERKStep (SUNDIALS) with the Verner 8-stage 6(5) embedded pair.

#include "integrators.hpp"
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

class ArkodeIntegrator final : public Integrator {
 public:
  ArkodeIntegrator(const System& system, const IntegratorOptions& options)
      : context_(system), options_(options), n_(system.state_size()) {
    SEPDYN_DEMAND(SUNContext_Create(nullptr, &sun_) == 0);
    y_ = N_VNew_Serial(n_, sun_);
    N_VConst(0.0, y_);
    mem_ = ERKStepCreate(rhs, 0.0, y_, sun_);
    SEPDYN_DEMAND(mem_ != nullptr);
    configure();
  }

  ~ArkodeIntegrator() override {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
    SUNContext_Free(&sun_);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    SEPDYN_DEMAND(x0.size() == n_);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(y_), n_) = x0;
    SEPDYN_DEMAND(ERKStepReInit(mem_, rhs, t0, y_) == ARK_SUCCESS);
    t_ = t0;
    context_.message.clear();
  }

  void advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    const int flag = ERKStepEvolve(mem_, t, y_, &t_, ARK_NORMAL);
    if (flag < 0) {
      throw SimulationError("ARKODE failed (flag " + std::to_string(flag) + ") " +
                                (context_.message.empty() ? "" : context_.message),
                            t_);
    }
    x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), n_);
  }

  IntegratorStats stats() const override {
    IntegratorStats s;
    ERKStepGetNumSteps(mem_, &s.steps);
    ERKStepGetNumRhsEvals(mem_, &s.rhs_evaluations);
    ERKStepGetNumErrTestFails(mem_, &s.error_test_failures);
    return s;
  }

 private:
  void configure() {
    ERKStepSetUserData(mem_, &context_);
    ERKStepSetErrHandlerFn(mem_, error_handler, &context_);
    ERKStepSStolerances(mem_, options_.relative_tolerance, options_.absolute_tolerance);
    ERKStepSetTableNum(mem_, ARKODE_VERNER_8_5_6);
    ERKStepSetMaxNumSteps(mem_, options_.max_steps);
    if (options_.max_step > 0.0) ERKStepSetMaxStep(mem_, options_.max_step);
  }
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
  void* mem_ = nullptr;
  double t_ = 0.0;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode(const System& system, const IntegratorOptions& options) {
  return std::make_unique<ArkodeIntegrator>(system, options);
}

}  // namespace sepdyn::detail
