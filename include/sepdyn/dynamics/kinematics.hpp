#pragma once
/// \file
/// Kinematics of bodies and points in the plane frame S.
///
/// Every body angle is linear in q (absolute or relative planar angles), so a point's Jacobian
/// is built from per-term rotations and Jdot qd has the closed form
/// \f[ \dot J \dot q = \sum_k \left(-R(\alpha_k) v_k\,\dot\alpha_k^2
///     + 2\dot\alpha_k S R(\alpha_k) e_k \dot q_{j_k}\right) \f]
/// over the terms R(alpha_k)(c_k + e_k q_{j_k}) of the point's position.

#include "sepdyn/dynamics/data.hpp"

namespace sepdyn {

/// Position, velocity, Jacobian and Jdot qd of a point.
struct PointKinematics {
  Vector2 position = Vector2::Zero();  ///< m, in S
  Vector2 velocity = Vector2::Zero();  ///< m/s
  Matrix2N jacobian;                   ///< d position / dq (2 x n)
  Vector2 bias = Vector2::Zero();      ///< Jdot qd, m/s^2
};

/// Computes every body's pose, velocity, Jacobians and Jdot qd into `data.bodies`.
/// \param[in] q  coordinates (dim model.num_coordinates())
/// \param[in] qd rates (dim model.num_coordinates())
void forward_kinematics(const Model& model,
                        Data& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd);

/// The same from the coordinates and rates already in `data.q`, `data.qd` (the simulation
/// writes its state there, saving a copy per evaluation).
void forward_kinematics(const Model& model, Data& data);

/// Kinematics of the point `local` (body frame) of body `body`; needs forward_kinematics first.
void point_kinematics(
    const Model& model, const Data& data, int body, const Vector2& local, PointKinematics& out);

/// Position in S of the point `local` of body `body`; needs forward_kinematics first.
Vector2 point_position(const Data& data, int body, const Vector2& local);

}  // namespace sepdyn
