#pragma once
/// \file
/// Linear-algebra types. The hot path (kinematics, mass matrix, force solve) works on matrices
/// whose storage is fixed at compile time (at most kMaxCoordinates / kMaxConstraints) and whose
/// size is set at run time: no heap allocation per evaluation, whatever the model.

#include <cmath>

#include <Eigen/Core>

namespace sepdyn {

/// Largest number of generalized coordinates (body plus base) a model may have.
inline constexpr int kMaxCoordinates = 24;
/// Largest number of active contact constraints at once.
inline constexpr int kMaxConstraints = 24;
/// Largest number of actuators.
inline constexpr int kMaxActuators = 24;

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;
/// Vector over the generalized coordinates (dim <= kMaxCoordinates).
using VectorN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCoordinates, 1>;
/// Square matrix over the generalized coordinates.
using MatrixN =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxCoordinates>;
/// 2 x n Jacobian of a planar point.
using Matrix2N = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxCoordinates>;
/// Vector over the active constraints.
using VectorC = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;
/// Constraint Jacobian (constraints x coordinates).
using MatrixCN =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConstraints, kMaxCoordinates>;
/// Coordinates x constraints.
using MatrixNC =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxConstraints>;
/// Square matrix over the active constraints.
using MatrixC =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConstraints, kMaxConstraints>;
/// Vector over the actuators.
using VectorU = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxActuators, 1>;

/// Planar rotation by angle `theta` (counter-clockwise about +z).
inline Matrix2 rotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Matrix2 r;
  r << c, -s, s, c;
  return r;
}

/// `perp(v)` = S v with S the rotation by +90 degrees: d/dtheta R(theta) v = S R(theta) v.
inline Vector2 perp(const Vector2& v) {
  return Vector2(-v.y(), v.x());
}

}  // namespace sepdyn
