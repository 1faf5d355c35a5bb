#include "sepdyn/contact/contact.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "../common/fixed_size.hpp"
#include "../dynamics/angle_columns.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {

const char* to_string(ContactMode mode) {
  switch (mode) {
    case ContactMode::Stuck:
      return "stuck";
    case ContactMode::Sliding:
      return "sliding";
    case ContactMode::Separated:
      return "separated";
  }
  return "?";
}

std::vector<Contact> compile_contacts(const Model& model, const std::vector<ContactSpec>& specs) {
  std::vector<Contact> contacts;
  std::set<std::string> names;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ContactSpec& s = specs[i];
    const std::string f = "contacts[" + std::to_string(i) + "]";
    check_input(!s.name.empty(), f + ".name", "''", "must not be empty");
    check_input(names.insert(s.name).second, f + ".name", "'" + s.name + "'",
                "is used by another contact; names must be unique");
    const std::string fc = "contacts." + s.name;
    const Point& p = model.point(s.point, fc + ".point");
    check_input(p.body != 0, fc + ".point", "'" + s.point + "'",
                "must be a point of a body, not of the base");
    check_input(std::isfinite(s.base_point.x()) && std::isfinite(s.base_point.y()),
                fc + ".base_point", s.base_point.transpose(), "must be finite");
    const double norm = s.normal.norm();
    check_input(std::isfinite(norm) && norm > 1e-12, fc + ".normal", s.normal.transpose(),
                "must be a finite non-zero vector");
    check_input(std::isfinite(s.friction_static) && s.friction_static >= 0.0,
                fc + ".friction_static", s.friction_static, "must be finite and >= 0");
    check_input(std::isfinite(s.friction_kinetic) && s.friction_kinetic >= 0.0 &&
                    s.friction_kinetic <= s.friction_static,
                fc + ".friction_kinetic", s.friction_kinetic,
                "must be finite, >= 0 and <= friction_static");
    check_input(!std::isnan(s.extent[0]) && !std::isnan(s.extent[1]) && s.extent[0] < s.extent[1] &&
                    s.extent[0] <= 0.0 && s.extent[1] >= 0.0,
                fc + ".extent", s.extent.transpose(),
                "[start, end] with start < end, start <= 0 <= end (m along the surface from 'at')");
    check_input(std::isfinite(s.restitution) && s.restitution >= 0.0 && s.restitution <= 1.0,
                fc + ".restitution", s.restitution, "must be in [0, 1] (0: plastic)");
    check_input(std::isfinite(s.radius) && s.radius >= 0.0, fc + ".wheel.radius", s.radius,
                "must be finite and > 0 (m)");
    check_input(std::isfinite(s.rolling_resistance) && s.rolling_resistance >= 0.0,
                fc + ".wheel.rolling_resistance", s.rolling_resistance, "must be finite and >= 0");
    check_input(s.rolling_resistance == 0.0 || !s.compliance, fc + ".wheel.rolling_resistance",
                s.rolling_resistance,
                "needs a rigid contact (a compliant one has no mode to hold the wheel with)");
    if (s.compliance) {
      const Compliance& k = *s.compliance;
      check_input(std::isfinite(k.stiffness) && k.stiffness > 0.0, fc + ".compliance.stiffness",
                  k.stiffness, "must be finite and > 0");
      check_input(std::isfinite(k.damping) && k.damping >= 0.0, fc + ".compliance.damping",
                  k.damping, "must be finite and >= 0");
      check_input(std::isfinite(k.exponent) && k.exponent >= 1.0, fc + ".compliance.exponent",
                  k.exponent, "must be finite and >= 1");
      check_input(std::isfinite(k.friction_velocity) && k.friction_velocity > 0.0,
                  fc + ".compliance.friction_velocity", k.friction_velocity,
                  "must be finite and > 0 (m/s)");
    }
    Contact c;
    if (!s.surface.empty()) {
      c.surface = -1;
      std::string names_of_bodies;
      for (std::size_t b = 0; b < model.bodies().size(); ++b) {
        if (model.bodies()[b].name == s.surface) c.surface = static_cast<int>(b);
        names_of_bodies += (b ? ", " : "") + model.bodies()[b].name;
      }
      check_input(c.surface >= 0, fc + ".surface", "'" + s.surface + "'",
                  "must name a body of the model (" + names_of_bodies + ")");
      check_input(c.surface != p.body, fc + ".surface", "'" + s.surface + "'",
                  "must be another body than the one carrying point '" + s.point + "'");
    }
    c.spec = s;
    if (s.compliance) {
      // no constraint rows: the rigid machinery (modes, events, impacts) sees a contact that is
      // never active, and the system adds the compliant force itself
      c.spec.unilateral = false;
      c.spec.mode = ContactMode::Separated;
    }
    c.body = p.body;
    c.local = p.local;
    c.roll_jacobian = model.bodies()[static_cast<std::size_t>(p.body)].angle_jacobian -
                      model.bodies()[static_cast<std::size_t>(c.surface)].angle_jacobian;
    c.normal = s.normal / norm;
    c.tangent = -perp(c.normal);
    contacts.push_back(c);
  }
  return contacts;
}

Vector2 Compliance::force(const Vector2& g, const Vector2& v, double mu) const {
  const double d = -g[1];
  if (!(d > 0.0)) return Vector2::Zero();
  const double dp = std::pow(d, exponent);
  const double rate = -v[1];
  const double damping_term = law == Law::HuntCrossley ? damping * dp * rate : damping * rate;
  const double normal = std::max(0.0, stiffness * dp + damping_term);
  return {-mu * normal * std::tanh(v[0] / friction_velocity), normal};
}

double Compliance::elastic_energy(const Vector2& g) const {
  const double d = -g[1];
  return d > 0.0 ? stiffness * std::pow(d, exponent + 1.0) / (exponent + 1.0) : 0.0;
}

double Compliance::elastic_force(const Vector2& g) const {
  const double d = -g[1];
  return d > 0.0 ? stiffness * std::pow(d, exponent) : 0.0;
}

Matrix2 base_rotation(const Data& data) {
  const BodyKinematics& b = data.bodies[0];
  Matrix2 r;
  r << b.cos, -b.sin, b.sin, b.cos;
  return r;
}

namespace {

template <int N>
void point_kinematics_n(const Model& model,
                        const Data& data,
                        const Contact& contact,
                        ContactKinematics& out) {
  using detail::view;
  const int n = model.num_coordinates();
  // the surface's body: the base, or another body of the tree
  const BodyKinematics& base = data.bodies[contact.surface];
  const Body& base_body = model.bodies()[contact.surface];
  const BodyKinematics& body = data.bodies[contact.body];
  const Body& body_model = model.bodies()[contact.body];
  // P = o + R c; its position relative to the base's origin, d = p_P - o_B
  const PointMotion p = body.point_motion(contact.local);
  out.point_position = p.position;
  const Vector2 d = p.position - base.origin;
  // contact frame axes in S: rows of E = [t n]^T R_B^T
  Eigen::Matrix2d E;
  E.row(0) = base.rotate(contact.tangent).transpose();
  E.row(1) = base.rotate(contact.normal).transpose();
  const Vector2 q_base(contact.tangent.dot(contact.spec.base_point),
                       contact.normal.dot(contact.spec.base_point));
  out.gap = E * d - q_base;
  out.along = out.gap[0];
  out.jacobian.resize(2, n);  // fixed capacity: no allocation
  auto jacobian = view<N>(out.jacobian);
  // P's Jacobian J_P = J_o + S R c a^T
  const Vector2 src = perp(p.rotated);
  if (base_body.dependencies.empty()) {
    // a surface that does not move in the plane (a still base, or one only spinning about the
    // vertical): its origin's Jacobian, bias and angular velocity are zero, and so are their
    // terms. J = E J_P
    // is formed as E J_o plus the body's rotation columns, without J_P
    jacobian.noalias() = E * view<N>(body.origin_jacobian);
    detail::add_angle_columns(body_model, E * src, jacobian);
    out.gap_rate = E * p.velocity;
    out.bias = E * p.bias;
    return;
  }
  // J = E [(J_P - J_OB) - S d a_B^T]
  Eigen::Matrix<double, 2, N, 0, 2, (N > 0 ? N : kMaxCoordinates)> rel =
      view<N>(body.origin_jacobian) - view<N>(base.origin_jacobian);
  detail::add_angle_columns(body_model, src, rel);
  const Vector2 sd = perp(d);
  detail::add_angle_columns(base_body, -sd, rel);
  // the velocity relative to the base's origin
  const Vector2 dv = p.velocity - base.origin_velocity;
  jacobian.noalias() = E * rel;
  const double w = base.omega;
  // gdot = E [dv - w S d]; Jdot qd = E [(b_P - b_OB) - 2 w S dv - w^2 d]
  out.gap_rate = E * (dv - w * sd);
  out.bias = E * ((p.bias - base.origin_bias) - 2.0 * w * perp(dv) - (w * w) * d);
}

// A wheel of radius R rolling on the surface: its point is the wheel's centre. The normal gap is
// the centre's less R; the tangential one adds R (theta_wheel - theta_surface), the arc rolled,
// so that its rate is the slip of the wheel's contact point against the surface's,
// t.(v_centre - v_surface(centre)) + R (w_wheel - w_surface), and a stuck contact rolls without
// slipping. The angles are linear in q: the extra Jacobian row is constant and adds no Jdot qd.
template <int N>
void contact_kinematics_n(const Model& model,
                          const Data& data,
                          const Contact& contact,
                          ContactKinematics& out) {
  point_kinematics_n<N>(model, data, contact, out);
  const double R = contact.spec.radius;
  if (R == 0.0) return;
  const Body& wheel = model.bodies()[contact.body];
  const Body& surface = model.bodies()[contact.surface];
  const BodyKinematics& w = data.bodies[contact.body];
  const BodyKinematics& s = data.bodies[contact.surface];
  out.gap[1] -= R;
  out.gap[0] += R * (w.angle - s.angle);
  out.roll_rate = w.omega - s.omega;
  out.gap_rate[0] += R * out.roll_rate;
  for (const auto& [k, coefficient] : wheel.angle_terms) out.jacobian(0, k) += R * coefficient;
  for (const auto& [k, coefficient] : surface.angle_terms) out.jacobian(0, k) -= R * coefficient;
}

}  // namespace

void contact_kinematics(const Model& model,
                        const Data& data,
                        const Contact& contact,
                        ContactKinematics& out) {
  detail::with_size(model.num_coordinates(), [&](auto N) {
    contact_kinematics_n<decltype(N)::value>(model, data, contact, out);
  });
}

}  // namespace sepdyn
