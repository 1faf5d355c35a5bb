#include "sepdyn/dynamics/kinematics.hpp"

#include <cmath>

#include "../common/fixed_size.hpp"
#include "angle_columns.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

using detail::add_angle_columns;
using detail::view;

template <int N>
void forward_kinematics_n(const Model& model, Data& data) {
  const double* q = data.q.data();
  const double* qd = data.qd.data();
  const auto& bodies = model.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    BodyKinematics& k = data.bodies[b];
    // a body that depends on no coordinate (a still or only spinning base) never moves: its
    // kinematics, computed on the first call, stand
    if (body.dependencies.empty() && k.constant) continue;
    k.constant = body.dependencies.empty();
    // angle and angular velocity, linear in q
    double angle = body.angle_offset, omega = 0.0;
    for (const auto& [j, coefficient] : body.angle_terms) {
      angle += coefficient * q[j];
      omega += coefficient * qd[j];
    }
    k.omega = omega;
    if (angle != k.angle) {  // a body whose angle has not changed (a still base) keeps its sincos
      k.angle = angle;
      k.cos = std::cos(angle);
      k.sin = std::sin(angle);
    }
    // origin: parent's origin plus this joint's terms
    auto origin_jacobian = view<N>(k.origin_jacobian);
    if (body.parent >= 0) {
      const BodyKinematics& p = data.bodies[body.parent];
      k.origin = p.origin;
      origin_jacobian = view<N>(p.origin_jacobian);
      k.origin_velocity = p.origin_velocity;
      k.origin_bias = p.origin_bias;
    } else {
      k.origin.setZero();
      origin_jacobian.setZero();
      k.origin_velocity.setZero();
      k.origin_bias.setZero();
    }
    for (const TranslationTerm& t : body.origin_terms) {
      Vector2 v = t.constant;
      if (t.coordinate >= 0) v += t.direction * q[t.coordinate];
      if (t.frame < 0) {  // plane frame: no rotation
        k.origin += v;
        if (t.coordinate >= 0) {
          origin_jacobian.col(t.coordinate) += t.direction;
          k.origin_velocity += t.direction * qd[t.coordinate];
        }
        continue;
      }
      const BodyKinematics& f = data.bodies[t.frame];
      const Vector2 rv = f.rotate(v);
      k.origin += rv;
      add_angle_columns(bodies[t.frame], perp(rv), origin_jacobian);
      // velocity w S R v (+ R e qd_j); Jdot qd: -R v w^2 (+ 2 w S R e qd_j for a sliding term)
      k.origin_velocity += f.omega * perp(rv);
      k.origin_bias -= rv * (f.omega * f.omega);
      if (t.coordinate >= 0) {
        const Vector2 re = f.rotate(t.direction);
        origin_jacobian.col(t.coordinate) += re;
        k.origin_velocity += re * qd[t.coordinate];
        k.origin_bias += 2.0 * f.omega * qd[t.coordinate] * perp(re);
      }
    }
    // centre of mass; its velocity from the origin's, carried along the terms (cheaper than
    // J qd over every column)
    const PointMotion c = k.point_motion(body.com);
    k.com = c.position;
    k.com_velocity = c.velocity;
    k.com_bias = c.bias;
    auto com_jacobian = view<N>(k.com_jacobian);
    com_jacobian = origin_jacobian;
    add_angle_columns(body, perp(c.rotated), com_jacobian);
  }
}

template <int N>
void point_kinematics_n(
    const Model& model, const Data& data, int body, const Vector2& local, PointKinematics& out) {
  const PointMotion p = data.bodies[body].point_motion(local);
  out.position = p.position;
  out.velocity = p.velocity;
  out.bias = p.bias;
  auto jacobian = view<N>(out.jacobian);
  jacobian = view<N>(data.bodies[body].origin_jacobian);
  add_angle_columns(model.bodies()[body], perp(p.rotated), jacobian);
}

}  // namespace

void forward_kinematics(const Model& model,
                        Data& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd) {
  const int n = model.num_coordinates();
  SEPDYN_DEMAND(q.size() == n && qd.size() == n);
  data.q = q;
  data.qd = qd;
  forward_kinematics(model, data);
}

void forward_kinematics(const Model& model, Data& data) {
  SEPDYN_DEMAND(data.q.size() == model.num_coordinates() && data.qd.size() == data.q.size());
  detail::with_size(model.num_coordinates(),
                    [&](auto N) { forward_kinematics_n<decltype(N)::value>(model, data); });
}

void point_kinematics(
    const Model& model, const Data& data, int body, const Vector2& local, PointKinematics& out) {
  out.jacobian.resize(2, model.num_coordinates());  // fixed capacity: no allocation
  detail::with_size(model.num_coordinates(), [&](auto N) {
    point_kinematics_n<decltype(N)::value>(model, data, body, local, out);
  });
}

Vector2 point_position(const Data& data, int body, const Vector2& local) {
  const BodyKinematics& k = data.bodies[body];
  return k.origin + k.rotate(local);
}

}  // namespace sepdyn
