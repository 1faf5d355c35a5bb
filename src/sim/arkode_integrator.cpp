// ARKODE ERKStep (SUNDIALS) with one of its embedded explicit pairs (ErkMethod).

#include "integrators.hpp"
#include <arkode/arkode_erkstep.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {

ARKodeButcherTable first_same_as_last(ARKodeButcherTable table) {
  const int s = table->stages;
  bool fsal = table->c[s - 1] == 1.0;
  for (int j = 0; j < s && fsal; ++j) fsal = table->A[s - 1][j] == table->b[j];
  if (fsal) return ARKodeButcherTable_Copy(table);
  const bool embedded = table->d != nullptr;
  ARKodeButcherTable out = ARKodeButcherTable_Alloc(s + 1, embedded ? SUNTRUE : SUNFALSE);
  SEPDYN_DEMAND(out != nullptr);
  for (int i = 0; i < s; ++i) {
    for (int j = 0; j < s; ++j) out->A[i][j] = table->A[i][j];
    out->c[i] = table->c[i];
    out->b[i] = table->b[i];
    if (embedded) out->d[i] = table->d[i];
  }
  for (int j = 0; j < s; ++j) out->A[s][j] = table->b[j];  // f(t + h, y_new), weight 0
  out->c[s] = 1.0;
  out->b[s] = 0.0;
  if (embedded) out->d[s] = 0.0;
  out->q = table->q;
  out->p = table->p;
  return out;
}

namespace {

ARKODE_ERKTableID table_id(ErkMethod method) {
  switch (method) {
    case ErkMethod::Verner65:
      return ARKODE_VERNER_8_5_6;
    case ErkMethod::DormandPrince54:
      return ARKODE_DORMAND_PRINCE_7_4_5;
    case ErkMethod::Fehlberg78:
      return ARKODE_FEHLBERG_13_7_8;
  }
  return ARKODE_VERNER_8_5_6;
}

// Degree of the Hermite interpolant between steps. Degree 5 evaluates the right-hand side at two
// interior points of every step that holds an output time, degree 4 at one; for Verner 6(5) the
// samples of paper case 2 at tolerance 1e-8 stay within 1e-8 rad with either (docs/simulation.md),
// so degree 4. Fehlberg 7(8)'s long steps need degree 5; Dormand-Prince gets 4 by default.
int interpolant_degree(ErkMethod method) {
  return method == ErkMethod::Fehlberg78 ? 5 : 4;
}

class ArkodeIntegrator final : public SundialsIntegrator {
 public:
  ArkodeIntegrator(const System& system, const IntegratorOptions& options)
      : SundialsIntegrator(system, options) {
    mem_ = ERKStepCreate(rhs, 0.0, y_, sun_);
    SEPDYN_DEMAND(mem_ != nullptr);
    ERKStepSetUserData(mem_, &context_);
    ERKStepSetErrHandlerFn(mem_, error_handler, &context_);
    ERKStepSStolerances(mem_, options.relative_tolerance, options.absolute_tolerance);
    // Verner 6(5) and Fehlberg 7(8) are not FSAL: first_same_as_last says why they get a stage
    ARKodeButcherTable original = ARKodeButcherTable_LoadERK(table_id(options.erk_method));
    ARKodeButcherTable table = first_same_as_last(original);
    SEPDYN_DEMAND(ERKStepSetTable(mem_, table) == ARK_SUCCESS);  // ERKStep keeps a copy
    ARKodeButcherTable_Free(table);
    ARKodeButcherTable_Free(original);
    SEPDYN_DEMAND(ERKStepSetInterpolantDegree(mem_, interpolant_degree(options.erk_method)) ==
                  ARK_SUCCESS);
    ERKStepSetMaxNumSteps(mem_, options.max_steps);
    if (options.max_step > 0.0) ERKStepSetMaxStep(mem_, options.max_step);
    if (const int ne = system.num_events(); ne > 0) {
      SEPDYN_DEMAND(ERKStepRootInit(mem_, ne, roots) == ARK_SUCCESS);
      std::vector<int> falling(static_cast<std::size_t>(ne), -1);  // events cross from above
      ERKStepSetRootDirection(mem_, falling.data());
      ERKStepSetNoInactiveRootWarn(mem_);
    }
  }

  ~ArkodeIntegrator() override { ERKStepFree(&mem_); }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    done_ = stats();  // re-initialising clears the solver's own counters
    load(t0, x0);
    SEPDYN_DEMAND(ERKStepReInit(mem_, rhs, t0, y_) == ARK_SUCCESS);
  }

  AdvanceResult advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    const int flag = step_to(
        t, [this](double to) { return ERKStepEvolve(mem_, to, y_, &t_, ARK_ONE_STEP); },
        [this](double at, int k, N_Vector v) { return ERKStepGetDky(mem_, at, k, v); });
    finish(flag, "ARKODE", t, x);
    if (flag == ARK_ROOT_RETURN) ERKStepGetRootInfo(mem_, context_.events.data());
    return {t_, flag == ARK_ROOT_RETURN};
  }

  void set_stop_time(double t) override {
    SEPDYN_DEMAND(ERKStepSetStopTime(mem_, t) == ARK_SUCCESS);
  }

  // ERKStepReInit keeps something of the steps before it: a run after another takes the same
  // steps to the bit but a few more (or fewer) right-hand sides and event checks (measured on
  // examples/separation/hop.yaml: 3 534 model evaluations after a whole run, 3 520 after a short
  // one, 3 523 new). A Simulator makes it again for each run.
  bool resets_as_new() const override { return false; }

  IntegratorStats stats() const override {
    IntegratorStats s;
    long steps = 0, rhs = 0, fails = 0;
    ERKStepGetNumSteps(mem_, &steps);
    ERKStepGetNumRhsEvals(mem_, &rhs);
    ERKStepGetNumErrTestFails(mem_, &fails);
    s.steps = done_.steps + steps;
    s.rhs_evaluations = done_.rhs_evaluations + rhs;
    s.error_test_failures = done_.error_test_failures + fails;
    return s;
  }

 private:
  void* mem_ = nullptr;
  IntegratorStats done_;  // counters of the segments before the last reset
};

}  // namespace

std::unique_ptr<Integrator> make_arkode(const System& system, const IntegratorOptions& options) {
  return std::make_unique<ArkodeIntegrator>(system, options);
}

}  // namespace sepdyn::detail
