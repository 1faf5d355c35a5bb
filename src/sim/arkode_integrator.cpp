// ARKODE ERKStep (SUNDIALS) with the Verner 8-stage 6(5) embedded pair.

#include "integrators.hpp"
#include <arkode/arkode_erkstep.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

class ArkodeIntegrator final : public SundialsIntegrator {
 public:
  ArkodeIntegrator(const System& system, const IntegratorOptions& options)
      : SundialsIntegrator(system, options) {
    mem_ = ERKStepCreate(rhs, 0.0, y_, sun_);
    SEPDYN_DEMAND(mem_ != nullptr);
    ERKStepSetUserData(mem_, &context_);
    ERKStepSetErrHandlerFn(mem_, error_handler, &context_);
    ERKStepSStolerances(mem_, options.relative_tolerance, options.absolute_tolerance);
    ERKStepSetTableNum(mem_, ARKODE_VERNER_8_5_6);
    ERKStepSetMaxNumSteps(mem_, options.max_steps);
    if (options.max_step > 0.0) ERKStepSetMaxStep(mem_, options.max_step);
  }

  ~ArkodeIntegrator() override { ERKStepFree(&mem_); }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    load(t0, x0);
    SEPDYN_DEMAND(ERKStepReInit(mem_, rhs, t0, y_) == ARK_SUCCESS);
  }

  void advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    finish(ERKStepEvolve(mem_, t, y_, &t_, ARK_NORMAL), "ARKODE", x);
  }

  IntegratorStats stats() const override {
    IntegratorStats s;
    ERKStepGetNumSteps(mem_, &s.steps);
    ERKStepGetNumRhsEvals(mem_, &s.rhs_evaluations);
    ERKStepGetNumErrTestFails(mem_, &s.error_test_failures);
    return s;
  }

 private:
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<Integrator> make_arkode(const System& system, const IntegratorOptions& options) {
  return std::make_unique<ArkodeIntegrator>(system, options);
}

}  // namespace sepdyn::detail
