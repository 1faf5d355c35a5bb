// Contact gap kinematics against finite differences, on a base that translates and tilts and
// on one that only spins.

#include "sepdyn/contact/contact.hpp"

#include "support/finite_difference.hpp"
#include "support/test_models.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/model/paper_biped.hpp"

namespace sepdyn {
namespace {

using test::derivative;
using test::MatrixNear;

ContactSpec tip_contact() {
  ContactSpec s;
  s.name = "tip";
  s.point = "tip";
  s.base_point = {0.3, -0.2};
  s.normal = {0.2, 1.0};  // a sloped surface
  return s;
}

void gap(const Model& model,
         const Contact& c,
         const Eigen::VectorXd& q,
         const Eigen::VectorXd& qd,
         ContactKinematics& out) {
  Data data(model);
  forward_kinematics(model, data, q, qd);
  out.jacobian = Matrix2N::Zero(2, q.size());
  contact_kinematics(model, data, c, out);
}

// the gap's Jacobian and Jdot qd against central differences, its rate against J qd
void expect_gap_derivatives_match_finite_differences(const Model& model, const Contact& c) {
  const int n = model.num_coordinates();
  const Eigen::VectorXd q = test::random_vector(n, 5, 1.0);
  const Eigen::VectorXd qd = test::random_vector(n, 6, 1.5);
  ContactKinematics k;
  gap(model, c, q, qd, k);
  Eigen::MatrixXd J_fd(2, n);
  for (int j = 0; j < n; ++j) {
    J_fd.col(j) = derivative(
        [&](double s) {
          ContactKinematics ks;
          Eigen::VectorXd qs = q;
          qs[j] += s;
          gap(model, c, qs, qd, ks);
          return Vector2(ks.gap);
        },
        1e-3);
  }
  const Vector2 bias_fd = derivative(
      [&](double s) {
        ContactKinematics ks;
        gap(model, c, q + s * qd, qd, ks);
        return Vector2(ks.jacobian * qd);
      },
      1e-3);
  ASSERT_GT(k.jacobian.norm(), 1.0);
  ASSERT_GT(k.bias.norm(), 0.1);
  EXPECT_TRUE(MatrixNear(k.jacobian, J_fd, 1e-8));
  EXPECT_TRUE(MatrixNear(k.bias, bias_fd, 1e-8));
  EXPECT_TRUE(MatrixNear(k.gap_rate, k.jacobian * qd, 1e-12));
}

TEST(ContactKinematics, GapDerivativesMatchFiniteDifferences) {
  const Model model = test::feature_model();
  ASSERT_FALSE(model.bodies()[0].dependencies.empty());  // the base moves in the plane
  expect_gap_derivatives_match_finite_differences(model,
                                                  compile_contacts(model, {tip_contact()}).front());
}

// a base that only spins about the vertical does not move in the plane: contact_kinematics
// then skips the base's terms, which must not change the result
TEST(ContactKinematics, GapDerivativesOnAStillBaseMatchFiniteDifferences) {
  const Model model = paper_biped();
  ASSERT_TRUE(model.bodies()[0].dependencies.empty());
  ContactSpec s;
  s.name = "foot2";
  s.point = "foot2";
  s.base_point = {0.3, -0.2};
  s.normal = {0.2, 1.0};
  expect_gap_derivatives_match_finite_differences(model, compile_contacts(model, {s}).front());
}

// a point of one leg against the other leg's segment: the surface's body moves, turns and
// takes the reaction, all through its own coordinates
TEST(ContactKinematics, GapDerivativesAgainstAnotherBodyMatchFiniteDifferences) {
  for (const double spin_radius : {0.0, 3.0}) {
    PaperBipedParameters p;
    p.r = spin_radius;
    const Model model = paper_biped(p);
    ContactSpec s;
    s.name = "legs";
    s.point = "foot3";
    s.surface = "leg2";
    s.base_point = {0.0, 0.0};  // the hip
    s.normal = {1.0, 0.0};
    expect_gap_derivatives_match_finite_differences(model, compile_contacts(model, {s}).front());
  }
}

// a wheel's gap adds the arc it has rolled and takes off its radius: its derivatives, on a
// moving tilting base and against another turning body, still match finite differences, and
// its tangential rate is the rim's slip against the surface
TEST(ContactKinematics, AWheelsGapDerivativesMatchFiniteDifferences) {
  const Model model = test::feature_model();
  ContactSpec s = tip_contact();
  s.radius = 0.25;
  const Contact on_base = compile_contacts(model, {s}).front();
  expect_gap_derivatives_match_finite_differences(model, on_base);
  PaperBipedParameters p;
  const Model biped = paper_biped(p);
  ContactSpec w;
  w.name = "wheel";
  w.point = "foot3";
  w.surface = "leg2";
  w.normal = {1.0, 0.0};
  w.radius = 0.1;
  expect_gap_derivatives_match_finite_differences(biped, compile_contacts(biped, {w}).front());
  // the gaps are the point's, less the radius, plus R (theta_wheel - theta_surface)
  const int n = model.num_coordinates();
  const Eigen::VectorXd q = test::random_vector(n, 5, 1.0), qd = test::random_vector(n, 6, 1.5);
  ContactKinematics point, wheel;
  ContactSpec plain = tip_contact();
  gap(model, compile_contacts(model, {plain}).front(), q, qd, point);
  gap(model, on_base, q, qd, wheel);
  Data data(model);
  forward_kinematics(model, data, q, qd);
  const double turned = data.bodies[on_base.body].angle - data.bodies[0].angle;
  const double turning = data.bodies[on_base.body].omega - data.bodies[0].omega;
  EXPECT_NEAR(wheel.gap[1], point.gap[1] - 0.25, 1e-14);
  EXPECT_NEAR(wheel.gap[0], point.gap[0] + 0.25 * turned, 1e-14);
  EXPECT_NEAR(wheel.gap_rate[0], point.gap_rate[0] + 0.25 * turning, 1e-13);
  EXPECT_DOUBLE_EQ(wheel.along, point.gap[0]);  // where it is along the surface
}

TEST(ContactSpecs, AWheelNeedsAPositiveRadius) {
  const Model model = test::feature_model();
  ContactSpec s = tip_contact();
  s.radius = -0.1;
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr(
                  "contacts.tip.wheel.radius = -0.1: must be finite and > 0 (m)")));
}

// the legs share the hip: the normal gap of leg 3's foot from leg 2's line is l sin(th3 - th2),
// and its tangential one -l cos(th3 - th2)
TEST(ContactKinematics, AGapAgainstAnotherLegIsTheAngleBetweenTheLegs) {
  const Model model = paper_biped();
  ContactSpec s;
  s.name = "legs";
  s.point = "foot3";
  s.surface = "leg2";
  s.normal = {1.0, 0.0};
  const Contact c = compile_contacts(model, {s}).front();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates());
  q << 0.1, 0.9, 0.2, 2.5, 3.3, 0.4;
  ContactKinematics k;
  gap(model, c, q, Eigen::VectorXd::Zero(q.size()), k);
  EXPECT_NEAR(k.gap[1], std::sin(3.3 - 2.5), 1e-12);
  EXPECT_NEAR(k.gap[0], -std::cos(3.3 - 2.5), 1e-12);
}

TEST(ContactSpecs, ASurfaceOnAnUnknownBodyOrOnThePointsOwnIsRejected) {
  const Model model = paper_biped();
  ContactSpec s;
  s.name = "legs";
  s.point = "foot3";
  s.surface = "knee";
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              testing::ThrowsMessage<InputError>(
                  testing::AllOf(testing::HasSubstr("contacts.legs.surface"),
                                 testing::HasSubstr("'knee'"), testing::HasSubstr("leg2"))));
  s.surface = "leg3";
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("another body")));
}

TEST(ContactKinematics, GapIsMeasuredInTheContactFrame) {
  // a unit normal (0, 1) gives tangent (1, 0): the gap is the point's base-frame offset from Q
  const Model model = test::feature_model();
  ContactSpec s = tip_contact();
  s.normal = {0.0, 2.0};
  const Contact c = compile_contacts(model, {s}).front();
  EXPECT_NEAR((c.normal - Vector2(0.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.tangent - Vector2(1.0, 0.0)).norm(), 0.0, 1e-15);
  const int n = model.num_coordinates();
  const Eigen::VectorXd q = test::random_vector(n, 9, 1.0);
  Data data(model);
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(n));
  ContactKinematics k;
  contact_kinematics(model, data, c, k);
  const Matrix2 R = base_rotation(data);
  const Vector2 expected =
      R.transpose() * (k.point_position - data.bodies[0].origin) - s.base_point;
  EXPECT_NEAR((k.gap - expected).norm(), 0.0, 1e-14);
}

TEST(ContactSpecs, InvalidSpecsAreRejectedWithTheField) {
  const Model model = test::feature_model();
  ContactSpec s = tip_contact();
  s.point = "nose";
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
                  "contacts.tip.point = 'nose': unknown point of model 'feature-model'")));
  s = tip_contact();
  s.normal = {0.0, 0.0};
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("contacts.tip.normal")));
  s = tip_contact();
  s.friction_kinetic = 2.0;
  s.friction_static = 1.0;
  EXPECT_THAT(
      [&] { compile_contacts(model, {s}); },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(
          "contacts.tip.friction_kinetic = 2: must be finite, >= 0 and <= friction_static")));
  s = tip_contact();
  s.point = "mark";
  EXPECT_THAT([&] { compile_contacts(model, {s}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("must be a point of a body, not of the base")));
  EXPECT_THAT(
      [&] {
        compile_contacts(model, {tip_contact(), tip_contact()});
      },
      ::testing::ThrowsMessage<InputError>(
          ::testing::HasSubstr("contacts[1].name = 'tip': is used by another contact")));
}

}  // namespace
}  // namespace sepdyn
