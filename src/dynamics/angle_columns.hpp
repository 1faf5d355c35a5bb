#pragma once
// Private: the Jacobian columns a body's angle contributes, shared by the body kinematics
// (kinematics.cpp) and the contact kinematics (contact.cpp).

#include "sepdyn/model/model.hpp"

namespace sepdyn::detail {

/// jacobian.col(k) += (d angle / d q_k) s for every coordinate k the body's angle is linear in.
/// With s = S R v (perp of a rotated vector) this adds the rotation part of d(R v)/dq.
template <typename Jacobian>
void add_angle_columns(const Body& body, const Vector2& s, Jacobian&& jacobian) {
  for (const auto& [k, coefficient] : body.angle_terms) jacobian.col(k) += coefficient * s;
}

}  // namespace sepdyn::detail
