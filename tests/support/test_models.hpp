#pragma once
// Models and helpers shared by the tests.

#include <functional>

#include <gtest/gtest.h>

#include "sepdyn/model/model.hpp"

namespace sepdyn::test {

/// A model that exercises every kinematic feature: a floating root (clockwise absolute angle),
/// a relative counter-clockwise child, an absolute child with an angle offset, a three-link
/// chain, and a base with x, y, tilt and spin (all dynamic, so every row of M and h counts).
/// Without `tilt` the base frame never turns, so the columns of the root's x and y (and the
/// base's) in every Jacobian are constant: the part of M that Model::constant_mass holds.
Model feature_model(bool tilt = true);

/// A pendulum: one link pinned to the base at `pivot` (base frame), centre of mass `length`
/// below the pivot at angle 0 (counter-clockwise from hanging down), inertia `inertia` about the
/// centre of mass; optional spin about the axis x = -spin_radius at constant `spin_rate`, and a
/// pivot actuator "tau" (on the link against the base).
Model pendulum(double mass,
               double length,
               double inertia,
               double g,
               Vector2 pivot = {0.0, 0.0},
               double spin_radius = 0.0,
               double spin_rate = 0.0);

/// A double pendulum pinned to a still base, relative joint angles, point masses.
Model double_pendulum(double m1, double l1, double m2, double l2, double g);

/// Deterministic pseudo-random vector in [-scale, scale].
Eigen::VectorXd random_vector(int n, unsigned seed, double scale = 1.0);

/// Matrices equal within an absolute tolerance (scaled by max(1, |expected|)), with a readable
/// failure message.
::testing::AssertionResult MatrixNear(const Eigen::MatrixXd& actual,
                                      const Eigen::MatrixXd& expected,
                                      double tolerance);

/// Central finite-difference Jacobian of f: R^n -> R^m at x.
Eigen::MatrixXd numeric_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
                                 const Eigen::VectorXd& x,
                                 double step);

}  // namespace sepdyn::test
