#pragma once
/// \file
/// Workspace of the dynamics algorithms (Pinocchio's Data, MuJoCo's mjData): every buffer is
/// sized once from a Model; evaluations then never allocate.

#include <vector>

#include "sepdyn/common/types.hpp"
#include "sepdyn/model/model.hpp"

namespace sepdyn {

/// Motion of a point fixed on a body, in S (without its Jacobian).
struct PointMotion {
  Vector2 rotated;   ///< R(angle) local: the point relative to the body's origin, m
  Vector2 position;  ///< m
  Vector2 velocity;  ///< m/s
  Vector2 bias;      ///< Jdot qd, m/s^2
};

/// Kinematics of one body at the current (q, qd), all in the plane frame S.
struct BodyKinematics {
  double angle = 0.0;  ///< counter-clockwise angle in S, rad
  double omega = 0.0;  ///< angular velocity, rad/s
  double cos = 1.0, sin = 0.0;
  Vector2 origin = Vector2::Zero();           ///< body-frame origin, m
  Matrix2N origin_jacobian;                   ///< d origin / dq (2 x n)
  Vector2 origin_velocity = Vector2::Zero();  ///< origin_jacobian qd, m/s
  Vector2 origin_bias = Vector2::Zero();      ///< Jdot qd of the origin, m/s^2
  Vector2 com = Vector2::Zero();              ///< centre of mass, m
  Matrix2N com_jacobian;                      ///< d com / dq (2 x n)
  Vector2 com_bias = Vector2::Zero();         ///< Jdot qd of the centre of mass
  Vector2 com_velocity = Vector2::Zero();     ///< m/s
  /// Set once computed for a body that depends on no coordinate: it is then not recomputed.
  bool constant = false;
  /// R(angle) v
  Vector2 rotate(const Vector2& v) const {
    return Vector2(cos * v.x() - sin * v.y(), sin * v.x() + cos * v.y());
  }
  /// The point `local` (body frame): o + R c, v_o + w S R c and b_o - R c w^2
  PointMotion point_motion(const Vector2& local) const {
    const Vector2 rc = rotate(local);
    return {rc, origin + rc, origin_velocity + omega * perp(rc),
            origin_bias - rc * (omega * omega)};
  }
};

/// Workspace for one model; one per thread.
class Data {
 public:
  explicit Data(const Model& model);

  int num_coordinates = 0;
  VectorN q;   ///< coordinates (dim n) that forward_kinematics(model, data) reads
  VectorN qd;  ///< their rates
  std::vector<BodyKinematics> bodies;
  MatrixN mass_matrix;  ///< M(q) (n x n), from mass_matrix()
  VectorN bias;         ///< h(q, qd) (dim n), from bias_forces()
};

}  // namespace sepdyn
