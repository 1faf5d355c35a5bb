// Jacobians and Jdot qd of points and centres of mass against finite differences of positions.

#include "sepdyn/dynamics/kinematics.hpp"

#include "support/finite_difference.hpp"
#include "support/test_models.hpp"
#include <gtest/gtest.h>

namespace sepdyn {
namespace {

using test::derivative;
using test::MatrixNear;

constexpr double kStep = 1e-3;
constexpr double kTol = 1e-8;

// positions of every centre of mass and of the named points at q
Eigen::VectorXd positions(const Model& model, const Eigen::VectorXd& q) {
  Data data(model);
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(q.size()));
  Eigen::VectorXd out(2 * (model.bodies().size() + model.points().size()));
  int i = 0;
  for (std::size_t b = 0; b < model.bodies().size(); ++b, i += 2) {
    out.segment<2>(i) = data.bodies[b].com;
  }
  for (const Point& p : model.points()) {
    out.segment<2>(i) = point_position(data, p.body, p.local);
    i += 2;
  }
  return out;
}

// analytic Jacobian rows and Jdot qd in the same layout as positions()
void analytic(const Model& model,
              const Eigen::VectorXd& q,
              const Eigen::VectorXd& qd,
              Eigen::MatrixXd& J,
              Eigen::VectorXd& bias,
              Eigen::VectorXd& velocity) {
  Data data(model);
  forward_kinematics(model, data, q, qd);
  const int rows = 2 * static_cast<int>(model.bodies().size() + model.points().size());
  J.resize(rows, q.size());
  bias.resize(rows);
  velocity.resize(rows);
  int i = 0;
  for (std::size_t b = 0; b < model.bodies().size(); ++b, i += 2) {
    J.middleRows<2>(i) = data.bodies[b].com_jacobian;
    bias.segment<2>(i) = data.bodies[b].com_bias;
    velocity.segment<2>(i) = data.bodies[b].com_velocity;
  }
  PointKinematics pk;
  for (const Point& p : model.points()) {
    point_kinematics(model, data, p.body, p.local, pk);
    J.middleRows<2>(i) = pk.jacobian;
    bias.segment<2>(i) = pk.bias;
    velocity.segment<2>(i) = pk.velocity;
    i += 2;
  }
}

class KinematicsTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(KinematicsTest, JacobianMatchesFiniteDifferences) {
  const Model model = test::feature_model();
  const int n = model.num_coordinates();
  const Eigen::VectorXd q = test::random_vector(n, GetParam(), 1.2);
  const Eigen::VectorXd qd = test::random_vector(n, GetParam() + 100, 2.0);
  Eigen::MatrixXd J;
  Eigen::VectorXd bias, velocity;
  analytic(model, q, qd, J, bias, velocity);
  Eigen::MatrixXd J_fd(J.rows(), n);
  for (int k = 0; k < n; ++k) {
    J_fd.col(k) = derivative(
        [&](double s) {
          Eigen::VectorXd qs = q;
          qs[k] += s;
          return positions(model, qs);
        },
        kStep);
  }
  ASSERT_GT(J.norm(), 1.0);  // not trivially zero
  EXPECT_TRUE(MatrixNear(J, J_fd, kTol));
  EXPECT_TRUE(MatrixNear(velocity, J * qd, 1e-12));
}

TEST_P(KinematicsTest, JdotQdMatchesFiniteDifferences) {
  const Model model = test::feature_model();
  const int n = model.num_coordinates();
  const Eigen::VectorXd q = test::random_vector(n, GetParam(), 1.2);
  const Eigen::VectorXd qd = test::random_vector(n, GetParam() + 100, 2.0);
  Eigen::MatrixXd J;
  Eigen::VectorXd bias, velocity;
  analytic(model, q, qd, J, bias, velocity);
  // Jdot qd = d/ds [J(q + s qd) qd] at s = 0
  const Eigen::VectorXd bias_fd = derivative(
      [&](double s) {
        Eigen::MatrixXd Js;
        Eigen::VectorXd b, v;
        analytic(model, q + s * qd, qd, Js, b, v);
        return Eigen::VectorXd(Js * qd);
      },
      kStep);
  ASSERT_GT(bias.norm(), 1.0);
  EXPECT_TRUE(MatrixNear(bias, bias_fd, kTol));
}

INSTANTIATE_TEST_SUITE_P(RandomStates, KinematicsTest, ::testing::Values(1u, 2u, 3u));

TEST(Kinematics, AngleOffsetsAndSensesCompose) {
  // root: clockwise absolute, offset 0.1 -> angle = 0.1 - th + phib (tilt); a is relative to
  // root, counter-clockwise, offset -0.2; b absolute clockwise offset 0.3
  const Model model = test::feature_model();
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates());
  const double th = 0.4, qa = -0.7, qb = 1.1, qc = 0.25, tilt = 0.15;
  q[model.coordinate_index("th")] = th;
  q[model.coordinate_index("qa")] = qa;
  q[model.coordinate_index("qb")] = qb;
  q[model.coordinate_index("qc")] = qc;
  q[model.coordinate_index("phib")] = tilt;
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(q.size()));
  EXPECT_NEAR(data.bodies[model.body_index("base")].angle, tilt, 1e-15);
  EXPECT_NEAR(data.bodies[model.body_index("root")].angle, tilt + 0.1 - th, 1e-15);
  EXPECT_NEAR(data.bodies[model.body_index("a")].angle, tilt + 0.1 - th - 0.2 + qa, 1e-15);
  EXPECT_NEAR(data.bodies[model.body_index("b")].angle, tilt + 0.3 - qb, 1e-15);
  EXPECT_NEAR(data.bodies[model.body_index("c")].angle, tilt + 0.3 - qb - qc, 1e-15);
}

TEST(Kinematics, FloatingCoordinatesAreInTheBaseFrame) {
  // the root's point (0.02, 0.03) sits at (x, y) of the tilted, translated base frame
  const Model model = test::feature_model();
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates());
  q[model.coordinate_index("x")] = 0.5;
  q[model.coordinate_index("y")] = 1.5;
  q[model.coordinate_index("th")] = 0.3;
  q[model.coordinate_index("xb")] = -0.4;
  q[model.coordinate_index("yb")] = 0.2;
  q[model.coordinate_index("phib")] = 0.6;
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(q.size()));
  const Vector2 expected = Vector2(-0.4, 0.2) + rotation(0.6) * Vector2(0.5, 1.5);
  const int root = model.body_index("root");
  const Vector2 actual = point_position(data, root, {0.02, 0.03});
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-14);
}

}  // namespace
}  // namespace sepdyn
