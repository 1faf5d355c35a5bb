// The explicit Runge-Kutta tables ARKODE runs for us keep their order (src/sim/integrators.hpp,
// first_same_as_last): y'' = -y and z' = cos(t) z, integrated with fixed steps h and h/2 by
// ERKStep itself, must show an error ratio of 2^order. Without the extra stage, SUNDIALS 6.4's
// ERKStep runs Verner 6(5) and Fehlberg 7(8) as third-order methods.

#include <cmath>
#include <string>

#include "integrators.hpp"
#include <arkode/arkode_erkstep.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

namespace sepdyn::detail {
namespace {

int oscillator(double t, N_Vector y, N_Vector ydot, void*) {
  const double* a = N_VGetArrayPointer(y);
  double* b = N_VGetArrayPointer(ydot);
  b[0] = a[1];
  b[1] = -a[0];
  b[2] = std::cos(t) * a[2];  // non-autonomous: the nodes c matter
  return 0;
}

struct FixedStepRun {
  double error = 0.0;
  long evaluations_per_step = 0;
};

// error at t = 4 against the exact (cos t, -sin t, exp(sin t))
FixedStepRun integrate(ARKodeButcherTable table, double h) {
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  N_Vector y = N_VNew_Serial(3, context);
  double* a = N_VGetArrayPointer(y);
  a[0] = 1.0, a[1] = 0.0, a[2] = 1.0;
  void* mem = ERKStepCreate(oscillator, 0.0, y, context);
  ERKStepSetTable(mem, table);
  ERKStepSetFixedStep(mem, h);
  const double end = 4.0;
  ERKStepSetStopTime(mem, end);
  double t = 0.0;
  EXPECT_GE(ERKStepEvolve(mem, end, y, &t, ARK_NORMAL), 0);
  long steps = 0, evaluations = 0;
  ERKStepGetNumSteps(mem, &steps);
  ERKStepGetNumRhsEvals(mem, &evaluations);
  FixedStepRun r;
  r.error = std::abs(a[0] - std::cos(end)) + std::abs(a[1] + std::sin(end)) +
            std::abs(a[2] - std::exp(std::sin(end)));
  r.evaluations_per_step =
      std::lround(static_cast<double>(evaluations - 1) / static_cast<double>(steps));
  ERKStepFree(&mem);
  N_VDestroy(y);
  SUNContext_Free(&context);
  return r;
}

struct OrderCase {
  const char* name;
  ARKODE_ERKTableID id;
  double step;  // large enough that the error at step / 2 is far above rounding
};

class ErkOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(ErkOrder, TheTableAsRunKeepsItsOrderAndCostsOneEvaluationPerStage) {
  ARKodeButcherTable original = ARKodeButcherTable_LoadERK(GetParam().id);
  ARKodeButcherTable table = first_same_as_last(original);
  const FixedStepRun coarse = integrate(table, GetParam().step);
  const FixedStepRun fine = integrate(table, GetParam().step / 2);
  const double observed = std::log2(coarse.error / fine.error);
  EXPECT_GT(observed, original->q - 0.3)
      << "order " << original->q << ", errors " << coarse.error << " " << fine.error;
  // an FSAL table reuses its last stage; any other costs its own stages, no more
  const bool fsal = table->stages == original->stages;
  EXPECT_EQ(fine.evaluations_per_step, original->stages - (fsal ? 1 : 0));
  ARKodeButcherTable_Free(table);
  ARKodeButcherTable_Free(original);
}

INSTANTIATE_TEST_SUITE_P(Tables,
                         ErkOrder,
                         ::testing::Values(OrderCase{"Verner65", ARKODE_VERNER_8_5_6, 0.2},
                                           OrderCase{"Fehlberg78", ARKODE_FEHLBERG_13_7_8, 0.4},
                                           OrderCase{"DormandPrince54", ARKODE_DORMAND_PRINCE_7_4_5,
                                                     0.1}),
                         [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace sepdyn::detail
