#include "support/test_models.hpp"

#include <random>
#include <sstream>

namespace sepdyn::test {

Model feature_model(bool tilt) {
  ModelBuilder b("feature-model", "base");
  b.set_gravity(9.81).set_spin_radius(1.7);
  b.add_body(
      {.name = "root", .mass = 7.0, .inertia = 0.9, .inertia_vertical = 0.4, .com = {0.1, -0.2}});
  b.add_body({.name = "a", .mass = 2.0, .inertia = 0.3, .com = {0.05, 0.4}});
  b.add_body({.name = "b", .mass = 1.5, .inertia = 0.2, .com = {-0.1, 0.3}});
  b.add_body({.name = "c", .mass = 0.8, .inertia = 0.05, .com = {0.0, 0.25}});
  b.add_floating("root", "x", "y", "th", {0.02, 0.03},
                 {AngleReference::Absolute, AngleSense::Clockwise, 0.1});
  b.add_revolute("root", "a", {0.2, -0.3}, {0.0, 0.05}, "qa",
                 {AngleReference::Relative, AngleSense::CounterClockwise, -0.2});
  b.add_revolute("a", "b", {0.0, 0.6}, {0.01, 0.0}, "qb",
                 {AngleReference::Absolute, AngleSense::Clockwise, 0.3});
  b.add_revolute("b", "c", {0.0, 0.5}, {0.0, 0.0}, "qc",
                 {AngleReference::Relative, AngleSense::Clockwise, 0.0});
  b.add_point("tip", "c", {0.05, 0.45});
  b.add_point("mark", "base", {0.3, 0.1});
  b.add_actuator({"ta", "a", "root", AngleSense::CounterClockwise});
  b.add_actuator({"tc", "c", "", AngleSense::Clockwise});
  for (BaseAxis axis : {BaseAxis::X, BaseAxis::Y, BaseAxis::Tilt, BaseAxis::Spin}) {
    if (axis == BaseAxis::Tilt && !tilt) continue;
    BaseCoordinateSpec c;
    c.axis = axis;
    c.mode = BaseMode::Dynamic;
    c.inertia = axis == BaseAxis::Spin ? 5.0 : 20.0;
    c.damping = 0.3;
    c.stiffness = 2.0;
    b.add_base_coordinate(c);
  }
  return b.build();
}

Model pendulum(double mass,
               double length,
               double inertia,
               double g,
               Vector2 pivot,
               double spin_radius,
               double spin_rate) {
  ModelBuilder b("pendulum");
  b.set_gravity(g).set_spin_radius(spin_radius);
  b.add_body({.name = "link", .mass = mass, .inertia = inertia, .com = {0.0, -length}});
  b.add_revolute("platform", "link", pivot, {0.0, 0.0}, "th");
  b.add_actuator({"tau", "link", "platform", AngleSense::CounterClockwise});
  if (spin_rate != 0.0) {
    BaseCoordinateSpec s;
    s.axis = BaseAxis::Spin;
    s.profile = MotionProfile::constant_rate(0.0, spin_rate);
    b.add_base_coordinate(s);
  }
  return b.build();
}

Model double_pendulum(double m1, double l1, double m2, double l2, double g) {
  ModelBuilder b("double-pendulum");
  b.set_gravity(g);
  b.add_body({.name = "upper", .mass = m1, .inertia = 0.0, .com = {0.0, -l1}});
  b.add_body({.name = "lower", .mass = m2, .inertia = 0.0, .com = {0.0, -l2}});
  b.add_revolute("platform", "upper", {0.0, 0.0}, {0.0, 0.0}, "th1");
  b.add_revolute("upper", "lower", {0.0, -l1}, {0.0, 0.0}, "th2",
                 {AngleReference::Relative, AngleSense::CounterClockwise, 0.0});
  return b.build();
}

Eigen::VectorXd random_vector(int n, unsigned seed, double scale) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> dist(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = dist(gen);
  return v;
}

::testing::AssertionResult MatrixNear(const Eigen::MatrixXd& actual,
                                      const Eigen::MatrixXd& expected,
                                      double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols()
                                         << " != " << expected.rows() << "x" << expected.cols();
  }
  for (Eigen::Index i = 0; i < actual.rows(); ++i) {
    for (Eigen::Index j = 0; j < actual.cols(); ++j) {
      const double e = expected(i, j), a = actual(i, j);
      if (!(std::abs(a - e) <= tolerance * std::max(1.0, std::abs(e)))) {
        std::ostringstream out;
        out << "entry (" << i << ", " << j << "): " << a << " vs expected " << e << " (tolerance "
            << tolerance << ")\nactual:\n"
            << actual << "\nexpected:\n"
            << expected;
        return ::testing::AssertionFailure() << out.str();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Eigen::MatrixXd numeric_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                 const Eigen::VectorXd& x,
                                 double step) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += step;
    xm[k] -= step;
    J.col(k) = (f(xp) - f(xm)) / (2.0 * step);
  }
  return J;
}

}  // namespace sepdyn::test
