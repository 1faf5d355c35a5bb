// The Eq. 8 solve: the equations of motion and the twice-differentiated constraints hold, the
// base receives the opposite force, and prescribed coordinates enter as kinematics.

#include "sepdyn/contact/constrained_dynamics.hpp"

#include "support/test_models.hpp"
#include <gtest/gtest.h>

#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/model/paper_biped.hpp"

namespace sepdyn {
namespace {

using test::MatrixNear;

std::vector<ContactSpec> tip_contact() {
  ContactSpec a;
  a.name = "tip";
  a.point = "tip";
  a.base_point = {0.1, 0.0};
  return {a};
}

TEST(ConstrainedDynamics, EquationsOfMotionAndConstraintsHold) {
  const Model model = test::feature_model();
  const auto contacts = compile_contacts(model, tip_contact());
  const int n = model.num_coordinates();
  Data data(model);
  ConstrainedData out(model, contacts.size());
  const Eigen::VectorXd q = test::random_vector(n, 31, 1.0);
  const Eigen::VectorXd qd = test::random_vector(n, 32, 1.0);
  forward_kinematics(model, data, q, qd);
  VectorN tau = test::random_vector(n, 33, 5.0);
  VectorN qdd_p = VectorN::Zero(n);
  const double alpha = 3.0;
  ASSERT_EQ(
      constrained_dynamics(model, data, contacts, {ContactMode::Stuck}, tau, qdd_p, alpha, out),
      SolveStatus::Ok);
  const Eigen::MatrixXd M = data.mass_matrix;
  const Eigen::VectorXd h = data.bias;
  const ContactKinematics& k = out.contacts[0];
  const Eigen::MatrixXd J = k.jacobian;
  const Eigen::VectorXd lambda = out.contact_force[0];
  const Eigen::VectorXd qdd = out.qdd;
  // M qdd + h = tau + J^T lambda
  EXPECT_TRUE(MatrixNear(M * qdd + h, tau + J.transpose() * lambda, 1e-10));
  // J qdd + Jdot qd = -2 alpha gdot - alpha^2 g
  EXPECT_TRUE(
      MatrixNear(J * qdd + k.bias, -2.0 * alpha * k.gap_rate - alpha * alpha * k.gap, 1e-10));
  ASSERT_GT(lambda.norm(), 1e-3);
}

TEST(ConstrainedDynamics, TheBaseFeelsTheOppositeForce) {
  // Gamma_1 = -Gamma_2: the generalized contact force J^T lambda is the force f on the body at P
  // plus -f on the base at the base point under P, each through its own point Jacobian
  const Model model = test::feature_model();
  const auto contacts = compile_contacts(model, tip_contact());
  const int n = model.num_coordinates();
  Data data(model);
  ConstrainedData out(model, contacts.size());
  const Eigen::VectorXd q = test::random_vector(n, 41, 1.0);
  forward_kinematics(model, data, q, test::random_vector(n, 42, 1.0));
  ASSERT_EQ(constrained_dynamics(model, data, contacts, {ContactMode::Stuck}, VectorN::Zero(n),
                                 VectorN::Zero(n), 0.0, out),
            SolveStatus::Ok);
  const Eigen::VectorXd generalized = out.contacts[0].jacobian.transpose() * out.contact_force[0];
  const Contact& c = contacts[0];
  const BodyKinematics& base = data.bodies[0];
  const Vector2 f_S = out.contact_force[0][0] * base.rotate(c.tangent) +
                      out.contact_force[0][1] * base.rotate(c.normal);
  PointKinematics on_body, on_base;
  point_kinematics(model, data, c.body, c.local, on_body);
  const Vector2 under_p = base_rotation(data).transpose() * (on_body.position - base.origin);
  point_kinematics(model, data, 0, under_p, on_base);
  const Eigen::VectorXd expected =
      on_body.jacobian.transpose() * f_S - on_base.jacobian.transpose() * f_S;
  ASSERT_GT(f_S.norm(), 1e-3);
  EXPECT_TRUE(MatrixNear(generalized, expected, 1e-10));
  // the body's root coordinates (in the base frame) carry f expressed in the base frame
  const Vector2 f_B = base_rotation(data).transpose() * f_S;
  EXPECT_NEAR(generalized[model.coordinate_index("x")], f_B.x(), 1e-10);
  EXPECT_NEAR(generalized[model.coordinate_index("y")], f_B.y(), 1e-10);
}

// Every contact stuck takes the compile-time-sized assembly and solve (the biped on a cart
// that tilts: 5 dynamic coordinates, then the prescribed xb and phib); one more contact,
// separated, adds no rows but sends the same physics through the general assembly: the two
// must agree, the base's accelerations entering both f_d (M_dp) and the constraint rows (J_p).
TEST(ConstrainedDynamics, TheSmallKernelAndTheGeneralAssemblyAgree) {
  const PaperBipedParameters p;
  ModelBuilder builder = paper_biped_builder(p);
  for (BaseAxis axis : {BaseAxis::X, BaseAxis::Tilt}) {
    BaseCoordinateSpec c;
    c.axis = axis;
    c.mode = BaseMode::Prescribed;
    c.profile = MotionProfile::sine(0.1, 2.0);
    builder.add_base_coordinate(c);
  }
  const Model model = builder.build();
  const int n = model.num_coordinates();
  ASSERT_EQ(n, 7);
  auto specs = paper_double_support(0.3);
  const auto feet = compile_contacts(model, specs);
  ContactSpec idle = specs[0];
  idle.name = "idle";
  specs.push_back(idle);
  const auto with_idle = compile_contacts(model, specs);
  Data data(model);
  Eigen::VectorXd q = test::random_vector(n, 51, 0.01);
  q.head(5) += paper_double_support_pose(p, 0.3, 0.1).head(5);
  forward_kinematics(model, data, q, test::random_vector(n, 52, 1.0));
  const VectorN tau = test::random_vector(n, 53, 5.0);
  VectorN betadd = VectorN::Zero(n);
  betadd[5] = 0.7;   // xb, m/s^2
  betadd[6] = -0.4;  // phib, rad/s^2
  ModeSet two{ContactMode::Stuck, ContactMode::Stuck};
  two.anchor[0] = 0.02;
  ModeSet three{ContactMode::Stuck, ContactMode::Stuck, ContactMode::Separated};
  three.anchor[0] = 0.02;
  ConstrainedData small(model, 2), general(model, 3);
  ASSERT_EQ(constrained_dynamics(model, data, feet, two, tau, betadd, 3.0, small), SolveStatus::Ok);
  ASSERT_EQ(constrained_dynamics(model, data, with_idle, three, tau, betadd, 3.0, general),
            SolveStatus::Ok);
  EXPECT_TRUE(MatrixNear(small.qdd, general.qdd, 1e-10));
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_TRUE(MatrixNear(small.contact_force[c], general.contact_force[c], 1e-9));
  }
  // the fast path solves without storing the system; stored on request, it is the general one
  EXPECT_FALSE(small.assembled);
  EXPECT_TRUE(general.assembled);
  assemble_constrained_system(feet, two, data, tau, betadd, 3.0, small);
  EXPECT_TRUE(MatrixNear(small.jacobian.topRows(4), general.jacobian.topRows(4), 0.0));
  EXPECT_TRUE(MatrixNear(small.rhs.head(4), general.rhs.head(4), 1e-12));
  EXPECT_TRUE(MatrixNear(small.mass_dd, general.mass_dd, 0.0));
  EXPECT_TRUE(MatrixNear(small.free_force, general.free_force, 1e-12));
  ASSERT_GT(small.contact_force[0].norm(), 1.0);
}

// two stuck contacts on one point duplicate their rows: J M^-1 J^T is singular, the motion is
// still determined (the one contact's), and the forces are not; the solve takes the least-norm
// ones, an equal share of the single contact's force each
// the tip contact and a second one on the same point
std::vector<ContactSpec> tip_contact_twice() {
  auto specs = tip_contact();
  ContactSpec again = specs[0];
  again.name = "again";
  specs.push_back(again);
  return specs;
}

TEST(ConstrainedDynamics, RedundantContactsGiveTheOneContactsMotionAndShareItsForce) {
  const Model model = test::feature_model();
  const auto one = compile_contacts(model, tip_contact());
  const auto two = compile_contacts(model, tip_contact_twice());
  const int n = model.num_coordinates();
  Data data(model);
  ConstrainedData single(model, 1), both(model, 2);
  forward_kinematics(model, data, test::random_vector(n, 51), test::random_vector(n, 52));
  const VectorN tau = test::random_vector(n, 53);
  ASSERT_EQ(constrained_dynamics(model, data, one, {ContactMode::Stuck}, tau, VectorN::Zero(n), 0.0,
                                 single),
            SolveStatus::Ok);
  ASSERT_EQ(constrained_dynamics(model, data, two, {ContactMode::Stuck, ContactMode::Stuck}, tau,
                                 VectorN::Zero(n), 0.0, both),
            SolveStatus::Ok);
  EXPECT_TRUE(both.redundant);
  EXPECT_FALSE(single.redundant);
  EXPECT_TRUE(test::MatrixNear(both.qdd, single.qdd, 1e-9));
  EXPECT_TRUE(test::MatrixNear(both.contact_force[0], 0.5 * single.contact_force[0], 1e-9));
  EXPECT_TRUE(test::MatrixNear(both.contact_force[1], 0.5 * single.contact_force[0], 1e-9));
  // a separated contact adds no rows
  EXPECT_EQ(constrained_dynamics(model, data, two, {ContactMode::Stuck, ContactMode::Separated},
                                 tau, VectorN::Zero(n), 0.0, both),
            SolveStatus::Ok);
  EXPECT_EQ(both.num_rows, 2);
  EXPECT_EQ(both.contact_force[1], Vector2::Zero());
}

// A redundant solve keeps the null space it found: the next one, at another state of the same
// stance, takes the least-norm forces from S + c N N' without an eigendecomposition, and gives
// what a fresh solve gives (to round-off). A solve with other rows in between (a contact
// separated) and the stance again still agree.
TEST(ConstrainedDynamics, TheKeptNullSpaceGivesTheFreshSolvesForces) {
  const Model model = test::feature_model();
  const auto two = compile_contacts(model, tip_contact_twice());
  const int n = model.num_coordinates();
  ConstrainedData kept(model, 2);
  const ModeSet stance = {ContactMode::Stuck, ContactMode::Stuck};
  const ModeSet one_off = {ContactMode::Stuck, ContactMode::Separated};
  int seed = 60;
  for (const ModeSet* modes : {&stance, &stance, &one_off, &stance}) {
    Data data(model);
    forward_kinematics(model, data, test::random_vector(n, seed), test::random_vector(n, seed + 1));
    const VectorN tau = test::random_vector(n, seed + 2);
    seed += 3;
    ConstrainedData fresh(model, 2);
    const Eigen::VectorXd before = kept.schur_eigen.eigenvalues();
    ASSERT_EQ(constrained_dynamics(model, data, two, *modes, tau, VectorN::Zero(n), 0.0, kept),
              SolveStatus::Ok);
    ASSERT_EQ(constrained_dynamics(model, data, two, *modes, tau, VectorN::Zero(n), 0.0, fresh),
              SolveStatus::Ok);
    EXPECT_EQ(kept.redundant, modes == &stance);
    const double scale = fresh.qdd.cwiseAbs().maxCoeff();
    EXPECT_TRUE(test::MatrixNear(kept.qdd, fresh.qdd, 1e-12 * scale));
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_TRUE(test::MatrixNear(kept.contact_force[c], fresh.contact_force[c],
                                   1e-12 * fresh.contact_force[0].norm()));
    }
    if (modes == &stance && before.size() == 4) {
      // the kept basis answered: the eigensolver still holds the earlier stance's S
      EXPECT_TRUE(test::MatrixNear(kept.schur_eigen.eigenvalues(), before, 0.0));
      EXPECT_FALSE(test::MatrixNear(fresh.schur_eigen.eigenvalues(), before, 1e-9));
    }
  }
}

}  // namespace
}  // namespace sepdyn
