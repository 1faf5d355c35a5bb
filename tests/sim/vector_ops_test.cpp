// sepdyn's serial vector operations (src/sim/vector_ops.hpp) against SUNDIALS' own: the same
// results on random vectors of several lengths, in place and out of place, and a clone carries
// them, and they allocate nothing. They do the same arithmetic in the same order, so the agreement
// is to the last bit, but for the norm (compared to 1e-15, as a sum may be reordered) and a linear
// combination with a coefficient 1 after its first term (taken first, on purpose).

#include "vector_ops.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "support/alloc_counter.hpp"
#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>

namespace sepdyn::detail {
namespace {

class VectorOps : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    SUNContext_Create(nullptr, &context_);
    ours_ = N_VNew_Serial(GetParam(), context_);
    N_VEnableFusedOps_Serial(ours_, SUNTRUE);
    use_compiled_vector_ops(ours_);
  }
  void TearDown() override {
    for (N_Vector v : made_) N_VDestroy(v);
    N_VDestroy(ours_);
    SUNContext_Free(&context_);
  }
  // a clone of the vector with our operations, filled with uniform(-2, 2) values
  N_Vector random() {
    N_Vector v = N_VClone(ours_);
    made_.push_back(v);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < GetParam(); ++i) NV_Ith_S(v, i) = u(rng_);
    return v;
  }
  N_Vector copy(N_Vector x) {
    N_Vector v = N_VClone(ours_);
    made_.push_back(v);
    N_VScale_Serial(1.0, x, v);
    return v;
  }
  void expect_equal(N_Vector a, N_Vector b, double tolerance = 0.0) {
    for (int i = 0; i < GetParam(); ++i)
      EXPECT_NEAR(NV_Ith_S(a, i), NV_Ith_S(b, i), tolerance) << i;
  }
  SUNContext context_ = nullptr;
  N_Vector ours_ = nullptr;
  std::vector<N_Vector> made_;
  std::mt19937 rng_{7};
};

TEST_P(VectorOps, TheSolversVectorsCarryTheCompiledOperations) {
  N_Vector clone = random();
  EXPECT_EQ(clone->ops->nvlinearcombination, ours_->ops->nvlinearcombination);
  EXPECT_NE(clone->ops->nvlinearcombination, &N_VLinearCombination_Serial);
  EXPECT_NE(clone->ops->nvlinearsum, &N_VLinearSum_Serial);
  EXPECT_NE(clone->ops->nvwrmsnorm, &N_VWrmsNorm_Serial);
  EXPECT_NE(clone->ops->nvconst, &N_VConst_Serial);
  EXPECT_NE(clone->ops->nvscalevectorarray, &N_VScaleVectorArray_Serial);
}

TEST_P(VectorOps, ElementwiseOperationsAgreeWithSundials) {
  N_Vector x = random(), y = random(), z = random(), ref = random();
  N_VLinearSum(0.3, x, -1.7, y, z);
  N_VLinearSum_Serial(0.3, x, -1.7, y, ref);
  expect_equal(z, ref);
  N_Vector in_place = copy(x), ref_in_place = copy(x);  // z = x
  N_VLinearSum(2.0, in_place, 0.5, y, in_place);
  N_VLinearSum_Serial(2.0, ref_in_place, 0.5, y, ref_in_place);
  expect_equal(in_place, ref_in_place);
  N_VScale(-0.25, x, z);
  N_VScale_Serial(-0.25, x, ref);
  expect_equal(z, ref);
  N_VAbs(x, z);
  N_VAbs_Serial(x, ref);
  expect_equal(z, ref);
  N_VInv(x, z);
  N_VInv_Serial(x, ref);
  expect_equal(z, ref);
  N_VAddConst(x, 1e-3, z);
  N_VAddConst_Serial(x, 1e-3, ref);
  expect_equal(z, ref);
  N_VConst(-3.5, z);
  N_VConst_Serial(-3.5, ref);
  expect_equal(z, ref);
}

TEST_P(VectorOps, VectorArrayScalingAgreesWithSundials) {
  // out of place, and in place as CVODE rescales its history (Z_i = X_i)
  std::vector<N_Vector> X = {random(), random(), random()}, Z = {random(), random(), random()};
  std::vector<N_Vector> ref = {random(), random(), random()};
  std::vector<double> c = {0.5, -1.25, 3.0};
  N_VScaleVectorArray(3, c.data(), X.data(), Z.data());
  N_VScaleVectorArray_Serial(3, c.data(), X.data(), ref.data());
  for (int j = 0; j < 3; ++j) expect_equal(Z[j], ref[j]);
  std::vector<N_Vector> in_place = {copy(X[0]), copy(X[1]), copy(X[2])};
  N_VScaleVectorArray(3, c.data(), in_place.data(), in_place.data());
  for (int j = 0; j < 3; ++j) expect_equal(in_place[j], ref[j]);
}

TEST_P(VectorOps, NormsAgreeWithSundials) {
  N_Vector x = random(), w = random();
  const double norm = N_VWrmsNorm_Serial(x, w);
  EXPECT_GT(norm, 0.1);
  EXPECT_NEAR(N_VWrmsNorm(x, w), norm, 1e-15 * norm);
  const double sum = N_VWSqrSumLocal_Serial(x, w);
  EXPECT_NEAR(N_VWSqrSumLocal(x, w), sum, 1e-15 * sum);
}

TEST_P(VectorOps, LinearCombinationsAgreeWithSundials) {
  for (const int nvec : {1, 2, 3, 8, 13, 20}) {  // 20: beyond the one-pass kernel's 16
    std::vector<N_Vector> X;
    std::vector<double> c;
    for (int i = 0; i < nvec; ++i) {
      X.push_back(random());
      c.push_back(0.1 * (i + 1) * (i % 2 == 0 ? 1.0 : -1.0));
    }
    N_Vector z = random(), ref = random();
    N_VLinearCombination(nvec, c.data(), X.data(), z);
    N_VLinearCombination_Serial(nvec, c.data(), X.data(), ref);
    expect_equal(z, ref);

    // in place, as the solvers update a stage or the solution: z is X_0, with c_0 = 1 and not
    for (const double c0 : {1.0, 0.75}) {
      c[0] = c0;
      std::vector<N_Vector> X_ref = X;
      X[0] = copy(X[0]);
      X_ref[0] = copy(X[0]);
      N_VLinearCombination(nvec, c.data(), X.data(), X[0]);
      N_VLinearCombination_Serial(nvec, c.data(), X_ref.data(), X_ref[0]);
      expect_equal(X[0], X_ref[0]);
    }
  }
}

TEST_P(VectorOps, ATermWithCoefficientOneIsTakenFirst) {
  // ERKStep's last stage y_n + h sum b_j F_j and its solution h sum b_j F_j + 0 F_s + y_n (a
  // first-same-as-last table): equal to the bit, so the event check at the step's end finds the
  // stage's evaluation (SUNDIALS' own order gives a different rounding)
  const double h = 0.0271828;
  std::vector<double> b = {0.1, 0.35, -0.2, 0.45, 0.3};
  std::vector<N_Vector> F;
  for (int j = 0; j < 5; ++j) F.push_back(random());
  N_Vector y = random(), F_last = random(), stage = random(), solution = random();
  std::vector<double> c_stage = {1.0}, c_solution;
  std::vector<N_Vector> X_stage = {y}, X_solution;
  for (int j = 0; j < 5; ++j) {
    c_stage.push_back(h * b[j]);
    X_stage.push_back(F[j]);
    c_solution.push_back(h * b[j]);
    X_solution.push_back(F[j]);
  }
  c_solution.push_back(0.0);
  X_solution.push_back(F_last);
  c_solution.push_back(1.0);
  X_solution.push_back(y);
  N_VLinearCombination(6, c_stage.data(), X_stage.data(), stage);
  N_VLinearCombination(7, c_solution.data(), X_solution.data(), solution);
  expect_equal(solution, stage);
  // against SUNDIALS' order, to rounding
  N_Vector reference = random();
  N_VLinearCombination_Serial(7, c_solution.data(), X_solution.data(), reference);
  expect_equal(solution, reference, 1e-15 * N_VMaxNorm(reference));
}

TEST_P(VectorOps, ALinearCombinationIntoAnyOfItsTermsIsExact) {
  // z = X_2 (SUNDIALS' own handles only z = X_0): against the sum formed out of place
  std::vector<N_Vector> X = {random(), random(), random(), random()};
  std::vector<double> c = {0.5, -1.25, 3.0, 0.125};
  N_Vector expected = random();
  N_VLinearCombination_Serial(4, c.data(), X.data(), expected);
  N_VLinearCombination(4, c.data(), X.data(), X[2]);
  expect_equal(X[2], expected, 1e-14);
}

TEST_P(VectorOps, ScaleAddMultiAgreesWithSundials) {
  N_Vector x = random();
  std::vector<N_Vector> Y = {random(), random(), random()}, Z = {random(), random(), random()},
                        Z_ref = {random(), random(), random()};
  double a[] = {0.5, -2.0, 1e-3};
  N_VScaleAddMulti(3, a, x, Y.data(), Z.data());
  N_VScaleAddMulti_Serial(3, a, x, Y.data(), Z_ref.data());
  for (int i = 0; i < 3; ++i) expect_equal(Z[i], Z_ref[i]);
  // in place (Z = Y), as CVODE's predictor does
  std::vector<N_Vector> Y_ref = {copy(Y[0]), copy(Y[1]), copy(Y[2])};
  N_VScaleAddMulti(3, a, x, Y.data(), Y.data());
  N_VScaleAddMulti_Serial(3, a, x, Y_ref.data(), Y_ref.data());
  for (int i = 0; i < 3; ++i) expect_equal(Y[i], Y_ref[i]);
}

TEST_P(VectorOps, AllocateNothing) {
  N_Vector x = random(), y = random(), z = random();
  N_Vector X[] = {x, y, z};
  double c[] = {0.5, 0.25, -1.0};
  test::AllocationCounter counter;
  N_VLinearSum(1.0, x, 2.0, y, z);
  N_VLinearCombination(3, c, X, z);
  N_VScaleAddMulti(2, c, x, X + 1, X + 1);
  EXPECT_GT(N_VWrmsNorm(x, y), 0.0);
  const long during = counter.count();
  // the counter is live for what these could allocate: Eigen's storage (SUNDIALS' own mallocs,
  // inside its shared libraries, are outside its reach)
  Eigen::VectorXd probe(64);
  probe.setZero();
  EXPECT_EQ(during, 0);
  EXPECT_GE(counter.count(), 1);
}

INSTANTIATE_TEST_SUITE_P(Lengths, VectorOps, ::testing::Values(1, 10, 13, 37));

}  // namespace
}  // namespace sepdyn::detail
