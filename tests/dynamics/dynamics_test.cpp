// M(q) and h(q, qd) against the Lagrangian, which is built here from positions only (velocities by
// finite differences of the kinematics), so the check is independent of the Jacobians.

#include "sepdyn/dynamics/dynamics.hpp"

#include "support/finite_difference.hpp"
#include "support/test_models.hpp"
#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {
namespace {

using test::derivative;
using test::MatrixNear;

struct Configuration {
  std::vector<Vector2> com;
  std::vector<double> angle;
};

Configuration configuration(const Model& model, const Eigen::VectorXd& q) {
  Data data(model);
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(q.size()));
  Configuration c;
  for (const auto& b : data.bodies) {
    c.com.push_back(b.com);
    c.angle.push_back(b.angle);
  }
  return c;
}

// T(q, qd): body velocities by differentiating positions along q + s qd
double kinetic(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const auto& bodies = model.bodies();
  double T = 0.0;
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Vector2 v =
        derivative([&](double s) { return configuration(model, q + s * qd).com[b]; }, 1e-4);
    const double w =
        derivative([&](double s) { return configuration(model, q + s * qd).angle[b]; }, 1e-4);
    T += 0.5 * bodies[b].mass * v.squaredNorm() + 0.5 * bodies[b].inertia * w * w;
  }
  const Configuration c = configuration(model, q);
  for (const auto& base : model.base_coordinates()) {
    T += 0.5 * base.spec.inertia * qd[base.index] * qd[base.index];
  }
  if (model.has_spin()) {
    // the plane turns about the vertical axis: each body moves at rho * betad out of the plane
    double phi = 0.0;
    for (std::size_t b = 1; b < bodies.size(); ++b) {
      const double rho = model.spin_radius() + c.com[b].x();
      phi += bodies[b].mass * rho * rho + bodies[b].inertia_vertical;
    }
    const double betad = qd[model.spin_index()];
    T += 0.5 * phi * betad * betad;
  }
  return T;
}

double potential(const Model& model, const Eigen::VectorXd& q) {
  const Configuration c = configuration(model, q);
  double V = 0.0;
  for (std::size_t b = 1; b < model.bodies().size(); ++b) {
    V += model.bodies()[b].mass * model.gravity() * c.com[b].y();
  }
  for (const auto& base : model.base_coordinates()) {
    V += 0.5 * base.spec.stiffness * q[base.index] * q[base.index];
  }
  return V;
}

// dT/dqd: T is quadratic in qd, so a central difference of step 1 is exact
Eigen::VectorXd momentum(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Eigen::VectorXd p(qd.size());
  for (int i = 0; i < qd.size(); ++i) {
    Eigen::VectorXd a = qd, b = qd;
    a[i] += 1.0;
    b[i] -= 1.0;
    p[i] = (kinetic(model, q, a) - kinetic(model, q, b)) / 2.0;
  }
  return p;
}

// (base tilts, seed): with a tilting base every Jacobian column changes with q; without, the
// translations' columns are constant and M's constant part comes from Model::constant_mass
class DynamicsTest : public ::testing::TestWithParam<std::tuple<bool, unsigned>> {
 protected:
  void SetUp() override {
    const int n = model.num_coordinates();
    const unsigned seed = std::get<1>(GetParam());
    q = test::random_vector(n, seed, 1.0);
    qd = test::random_vector(n, seed + 50, 1.5);
    forward_kinematics(model, data, q, qd);
  }
  Model model = test::feature_model(std::get<0>(GetParam()));
  Data data{model};
  Eigen::VectorXd q, qd;
};

TEST_P(DynamicsTest, MassMatrixIsTheHessianOfKineticEnergy) {
  const Eigen::MatrixXd M = mass_matrix(model, data);
  const int n = model.num_coordinates();
  Eigen::MatrixXd M_fd(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // polarization of the quadratic form T(v) = 1/2 v' M v
      const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i), ej = Eigen::VectorXd::Unit(n, j);
      M_fd(i, j) = kinetic(model, q, ei + ej) - kinetic(model, q, ei) - kinetic(model, q, ej);
    }
  }
  EXPECT_TRUE(MatrixNear(M, M_fd, 1e-8));
  EXPECT_TRUE(MatrixNear(M, M.transpose(), 1e-14));
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
}

TEST_P(DynamicsTest, BiasForcesFollowFromLagrangesEquations) {
  // h = d/dt(dT/dqd) at qdd = 0 - dL/dq + damping
  //   = (d p / dq) qd - dT/dq + dV/dq + C qd
  const Eigen::VectorXd h = bias_forces(model, data);
  const Eigen::VectorXd dpdq_qd =
      derivative([&](double s) { return momentum(model, q + s * qd, qd); }, 1e-3);
  Eigen::VectorXd dL(q.size());
  for (int k = 0; k < q.size(); ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(q.size(), k);
    dL[k] = derivative(
        [&](double s) { return kinetic(model, q + s * e, qd) - potential(model, q + s * e); },
        1e-3);
  }
  Eigen::VectorXd damping = Eigen::VectorXd::Zero(q.size());
  for (const auto& b : model.base_coordinates()) damping[b.index] = b.spec.damping * qd[b.index];
  const Eigen::VectorXd h_fd = dpdq_qd - dL + damping;
  ASSERT_GT(h.norm(), 1.0);
  EXPECT_TRUE(MatrixNear(h, h_fd, 1e-7));
}

TEST_P(DynamicsTest, EnergyAndSpinMomentumAgreeWithTheMassMatrix) {
  const Eigen::MatrixXd M = mass_matrix(model, data);
  EXPECT_NEAR(kinetic_energy(model, data), 0.5 * qd.dot(M * qd), 1e-12);
  EXPECT_NEAR(kinetic_energy(model, data), kinetic(model, q, qd), 1e-9);
  EXPECT_NEAR(potential_energy(model, data), potential(model, q), 1e-12);
  // the angular momentum about the axis is dL/dbetad
  const int s = model.spin_index();
  EXPECT_NEAR(spin_angular_momentum(model, data), (M * qd)[s], 1e-12);
}

TEST_P(DynamicsTest, CentreOfMassVelocityIsTheRateOfTheCentreOfMass) {
  const Vector2 v = centre_of_mass_velocity(model, data);
  const Vector2 v_fd = derivative(
      [&](double s) {
        Data d(model);
        forward_kinematics(model, d, q + s * qd, qd);
        return centre_of_mass(model, d);
      },
      1e-3);
  ASSERT_GT(v.norm(), 0.1);
  EXPECT_TRUE(MatrixNear(v, v_fd, 1e-9));
}

INSTANTIATE_TEST_SUITE_P(RandomStates,
                         DynamicsTest,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(11u, 12u, 13u)));

TEST(Dynamics, CentrifugalForceOfAPointMassOnAStillArm) {
  // a point mass m at rest at distance rho from the axis feels m betad^2 rho outward: h_x = -that
  ModelBuilder b("mass");
  b.set_spin_radius(2.0).set_gravity(0.0);
  b.add_body({.name = "m", .mass = 3.0, .inertia = 0.0});
  b.add_floating("m", "x", "y", "th");
  BaseCoordinateSpec spin;
  spin.axis = BaseAxis::Spin;
  b.add_base_coordinate(spin);
  const Model model = b.build();
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4), qd = Eigen::VectorXd::Zero(4);
  q[0] = 0.5;   // rho = 2.5
  qd[3] = 1.5;  // betad
  forward_kinematics(model, data, q, qd);
  const VectorN& h = bias_forces(model, data);
  EXPECT_NEAR(h[0], -3.0 * 1.5 * 1.5 * 2.5, 1e-12);
  EXPECT_NEAR(h[1], 0.0, 1e-12);
}

}  // namespace
}  // namespace sepdyn
