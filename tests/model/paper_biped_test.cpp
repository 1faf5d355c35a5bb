// The built-in paper biped against equations derived by hand from docs/paper-biped.md
// (not from sepdyn's code): geometry, mass matrix, velocity products (the paper's B with its
// (th1, th3) typo corrected), gravity (G corrected), centrifugal terms, dC/dW, E and K_kp.

#include "sepdyn/model/paper_biped.hpp"

#include <cmath>
#include <numbers>

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/contact/contact.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {
namespace {

using test::MatrixNear;
constexpr double kTol = 1e-12;

class PaperBiped : public ::testing::TestWithParam<unsigned> {
 protected:
  void SetUp() override {
    q = test::random_vector(6, GetParam(), 1.0);
    q[3] += std::numbers::pi;  // legs roughly down
    q[4] += std::numbers::pi;
    qd = test::random_vector(6, GetParam() + 7, 2.0);
  }
  void evaluate(const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    forward_kinematics(model, data, qq, vv);
  }
  PaperBipedParameters p;
  Model model = paper_biped(p);
  Data data{model};
  Eigen::VectorXd q, qd;
};

TEST_P(PaperBiped, GeometryFollowsTheReference) {
  evaluate(q, qd);
  const double x = q[0], y = q[1], th1 = q[2], th2 = q[3], th3 = q[4];
  const Vector2 hip(x - p.k1 * std::sin(th1), y - p.k1 * std::cos(th1));
  const Vector2 com2 = hip + p.k2 * Vector2(std::sin(th2), std::cos(th2));
  const Vector2 com3 = hip + p.k3 * Vector2(std::sin(th3), std::cos(th3));
  const Vector2 foot2 = hip + p.l2 * Vector2(std::sin(th2), std::cos(th2));
  const Vector2 foot3 = hip + p.l3 * Vector2(std::sin(th3), std::cos(th3));
  EXPECT_NEAR((data.bodies[model.body_index("torso")].com - Vector2(x, y)).norm(), 0.0, kTol);
  EXPECT_NEAR((data.bodies[model.body_index("leg2")].com - com2).norm(), 0.0, kTol);
  EXPECT_NEAR((data.bodies[model.body_index("leg3")].com - com3).norm(), 0.0, kTol);
  const Point& f2 = model.point("foot2");
  const Point& f3 = model.point("foot3");
  const Point& h = model.point("hip");
  EXPECT_NEAR((point_position(data, f2.body, f2.local) - foot2).norm(), 0.0, kTol);
  EXPECT_NEAR((point_position(data, f3.body, f3.local) - foot3).norm(), 0.0, kTol);
  EXPECT_NEAR((point_position(data, h.body, h.local) - hip).norm(), 0.0, kTol);
}

TEST_P(PaperBiped, MassMatrixDerivedByHand) {
  evaluate(q, qd);
  const double th1 = q[2], th2 = q[3], th3 = q[4];
  const double mt = p.m1 + p.m2 + p.m3, m23 = p.m2 + p.m3;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(5, 5);
  J(0, 0) = J(1, 1) = mt;
  J(0, 2) = -m23 * p.k1 * std::cos(th1);
  J(1, 2) = m23 * p.k1 * std::sin(th1);
  J(0, 3) = p.m2 * p.k2 * std::cos(th2);
  J(1, 3) = -p.m2 * p.k2 * std::sin(th2);
  J(0, 4) = p.m3 * p.k3 * std::cos(th3);
  J(1, 4) = -p.m3 * p.k3 * std::sin(th3);
  J(2, 2) = p.I1 + m23 * p.k1 * p.k1;
  J(2, 3) = -p.m2 * p.k1 * p.k2 * std::cos(th1 - th2);
  J(2, 4) = -p.m3 * p.k1 * p.k3 * std::cos(th1 - th3);
  J(3, 3) = p.I2 + p.m2 * p.k2 * p.k2;
  J(4, 4) = p.I3 + p.m3 * p.k3 * p.k3;
  J = J.selfadjointView<Eigen::Upper>();
  const MatrixN& M = mass_matrix(model, data);
  EXPECT_TRUE(MatrixNear(M.topLeftCorner(5, 5), J, kTol));
  EXPECT_TRUE(MatrixNear(M.block(0, 5, 5, 1), Eigen::VectorXd::Zero(5), kTol));
}

TEST_P(PaperBiped, VelocityProductsAreThePapersBCorrected) {
  PaperBipedParameters no_gravity = p;
  no_gravity.g = 0.0;
  const Model m0 = paper_biped(no_gravity);
  Data d0(m0);
  Eigen::VectorXd v = qd;
  v[5] = 0.0;  // no spin rate
  forward_kinematics(m0, d0, q, v);
  const double th1 = q[2], th2 = q[3], th3 = q[4];
  const double w1 = v[2], w2 = v[3], w3 = v[4];
  const double m23 = p.m2 + p.m3;
  Eigen::VectorXd Bw(5);
  Bw[0] = m23 * p.k1 * w1 * w1 * std::sin(th1) - p.m2 * p.k2 * w2 * w2 * std::sin(th2) -
          p.m3 * p.k3 * w3 * w3 * std::sin(th3);
  Bw[1] = m23 * p.k1 * w1 * w1 * std::cos(th1) - p.m2 * p.k2 * w2 * w2 * std::cos(th2) -
          p.m3 * p.k3 * w3 * w3 * std::cos(th3);
  // the printed (th1, th3) entry has th1dot where th3dot belongs
  Bw[2] = p.m2 * p.k1 * p.k2 * w2 * w2 * std::sin(th2 - th1) +
          p.m3 * p.k1 * p.k3 * w3 * w3 * std::sin(th3 - th1);
  Bw[3] = p.m2 * p.k1 * p.k2 * w1 * w1 * std::sin(th1 - th2);
  Bw[4] = p.m3 * p.k1 * p.k3 * w1 * w1 * std::sin(th1 - th3);
  const VectorN& h = bias_forces(m0, d0);
  ASSERT_GT(Bw.norm(), 1.0);
  EXPECT_TRUE(MatrixNear(h.head(5), Bw, kTol));
}

TEST_P(PaperBiped, GravityAndCentrifugalTermsDerivedFromEnergy) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  const double betad = 1.3;
  v[5] = betad;
  evaluate(q, v);
  const double x = q[0], th1 = q[2], th2 = q[3], th3 = q[4], g = p.g;
  // -g G with the y row carrying the whole weight and the th2 row's sign corrected
  Eigen::VectorXd gravity(5);
  gravity << 0.0, (p.m1 + p.m2 + p.m3) * g, (p.m2 + p.m3) * p.k1 * g * std::sin(th1),
      -p.m2 * p.k2 * g * std::sin(th2), -p.m3 * p.k3 * g * std::sin(th3);
  // centrifugal generalized force betad^2 sum m_i rho_i d x_i/dq, rho_i = r + x_i
  const double x2 = x - p.k1 * std::sin(th1) + p.k2 * std::sin(th2);
  const double x3 = x - p.k1 * std::sin(th1) + p.k3 * std::sin(th3);
  const double rho1 = p.r + x, rho2 = p.r + x2, rho3 = p.r + x3;
  Eigen::VectorXd cen(5);
  cen << p.m1 * rho1 + p.m2 * rho2 + p.m3 * rho3, 0.0,
      -(p.m2 * rho2 + p.m3 * rho3) * p.k1 * std::cos(th1), p.m2 * rho2 * p.k2 * std::cos(th2),
      p.m3 * rho3 * p.k3 * std::cos(th3);
  const VectorN& h = bias_forces(model, data);
  EXPECT_TRUE(MatrixNear(h.head(5), gravity - betad * betad * cen, kTol));
}

TEST_P(PaperBiped, FootJacobianIsThePapersPrintedDCdW) {
  evaluate(q, qd);
  const auto contacts = compile_contacts(model, paper_double_support(0.7));
  const double th1 = q[2], th2 = q[3], th3 = q[4];
  const double k1 = p.k1, l2 = p.l2, l3 = p.l3;
  Eigen::MatrixXd dCdW(5, 4);  // rows x, y, th1, th2, th3; columns F2, G2, F3, G3
  dCdW << 1, 0, 1, 0,          //
      0, 1, 0, 1,              //
      -k1 * std::cos(th1), k1 * std::sin(th1), -k1 * std::cos(th1), k1 * std::sin(th1),  //
      l2 * std::cos(th2), -l2 * std::sin(th2), 0, 0,                                     //
      0, 0, l3 * std::cos(th3), -l3 * std::sin(th3);
  Eigen::MatrixXd J(4, 5);
  ContactKinematics ck;
  for (int c = 0; c < 2; ++c) {
    contact_kinematics(model, data, contacts[c], ck);
    J.middleRows(2 * c, 2) = ck.jacobian.leftCols(5);
  }
  EXPECT_TRUE(MatrixNear(J.transpose(), dCdW, kTol));
}

TEST(PaperBipedActuators, MapIsThePapersEAndCoActivationIsKkp) {
  const Model model = paper_biped();
  Eigen::MatrixXd E(3, 3);
  E << 1, -1, 0, -1, 0, 1, 0, 1, -1;
  const Eigen::MatrixXd S = model.actuator_map();
  EXPECT_TRUE(MatrixNear(S.middleRows(2, 3), E, 0.0));
  EXPECT_TRUE(MatrixNear(S.topRows(2), Eigen::MatrixXd::Zero(2, 3), 0.0));
  EXPECT_TRUE(MatrixNear(S.row(5), Eigen::MatrixXd::Zero(1, 3), 0.0));
  const double kp1 = 300.0, kp2 = 250.0, kp3 = 200.0;
  Eigen::MatrixXd Kkp(3, 3);  // as printed in the paper's stability section
  Kkp << kp1 + kp2, -kp1, -kp2, -kp1, kp1 + kp3, -kp3, -kp2, -kp3, kp2 + kp3;
  const Eigen::MatrixXd Es = S.middleRows(2, 3);
  EXPECT_TRUE(
      MatrixNear(Es * Eigen::Vector3d(kp1, kp2, kp3).asDiagonal() * Es.transpose(), Kkp, 1e-14));
  // internal torques: every column sums to zero, E is singular with null space [1, 1, 1]
  EXPECT_TRUE(MatrixNear(Es.colwise().sum(), Eigen::RowVector3d::Zero(), 0.0));
  EXPECT_NEAR((Es * Eigen::Vector3d::Ones()).norm(), 0.0, 0.0);
}

TEST(PaperBipedActuators, AnkleTorqueActsOnTheStanceLegAgainstThePlatform) {
  PaperBipedParameters p;
  p.ankle_actuators = true;
  const Model model = paper_biped(p);
  const Eigen::VectorXd column = model.actuator_map().col(model.actuator_index("ankle2"));
  EXPECT_TRUE(MatrixNear(column, Eigen::VectorXd::Unit(6, 3), 0.0));
}

TEST(PaperBipedPose, DoubleSupportPosePutsTheFeetOnTheirPins) {
  const PaperBipedParameters p;
  const Model model = paper_biped(p);
  Data data(model);
  const double half = std::sin(std::numbers::pi / 4.0);
  const Eigen::VectorXd q = paper_double_support_pose(p, half, 0.2);
  EXPECT_NEAR(q[3], 3.0 * std::numbers::pi / 4.0, 1e-15);
  EXPECT_NEAR(q[4], 5.0 * std::numbers::pi / 4.0, 1e-15);
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(6));
  const Point& f2 = model.point("foot2");
  const Point& f3 = model.point("foot3");
  EXPECT_NEAR((point_position(data, f2.body, f2.local) - Vector2(half, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((point_position(data, f3.body, f3.local) - Vector2(-half, 0.0)).norm(), 0.0, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(RandomStates, PaperBiped, ::testing::Values(21u, 22u, 23u));

}  // namespace
}  // namespace sepdyn
