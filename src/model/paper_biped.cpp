#include "sepdyn/model/paper_biped.hpp"

#include <cmath>
#include <numbers>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

BaseCoordinateSpec paper_spin_constant_rate(double rate) {
  BaseCoordinateSpec s;
  s.axis = BaseAxis::Spin;
  s.mode = BaseMode::Prescribed;
  s.profile = MotionProfile::constant_rate(0.0, rate);
  return s;
}

BaseCoordinateSpec paper_spin_sine_rate() {
  BaseCoordinateSpec s;
  s.axis = BaseAxis::Spin;
  s.mode = BaseMode::Prescribed;
  s.profile = MotionProfile::sine(1.0, std::numbers::pi).of_rate(0.0);
  return s;
}

void add_paper_biped(ModelBuilder& b, const PaperBipedParameters& p, const std::string& prefix) {
  const auto n = [&](const char* name) { return prefix + name; };
  b.add_body({.name = n("torso"), .mass = p.m1, .inertia = p.I1, .com = {0.0, 0.0}});
  b.add_body({.name = n("leg2"), .mass = p.m2, .inertia = p.I2, .com = {0.0, p.k2}});
  b.add_body({.name = n("leg3"), .mass = p.m3, .inertia = p.I3, .com = {0.0, p.k3}});
  // absolute angles from +y towards +x: clockwise in the x-right, y-up plane
  const AngleOptions absolute_cw{AngleReference::Absolute, AngleSense::Clockwise, 0.0};
  b.add_floating(n("torso"), n("x"), n("y"), n("th1"), Vector2::Zero(), absolute_cw);
  // a leg's frame sits at the hip and points along the leg (th = pi: straight down)
  b.add_revolute(n("torso"), n("leg2"), {0.0, -p.k1}, Vector2::Zero(), n("th2"), absolute_cw);
  b.add_revolute(n("torso"), n("leg3"), {0.0, -p.k1}, Vector2::Zero(), n("th3"), absolute_cw);
  b.add_point(n("hip"), n("torso"), {0.0, -p.k1});
  b.add_point(n("head"), n("torso"), {0.0, p.k1});
  b.add_point(n("foot2"), n("leg2"), {0.0, p.l2});
  b.add_point(n("foot3"), n("leg3"), {0.0, p.l3});
  // the legs' midpoints, for contacts of one leg against the other
  b.add_point(n("mid2"), n("leg2"), {0.0, p.l2 / 2});
  b.add_point(n("mid3"), n("leg3"), {0.0, p.l3 / 2});
  // E's columns: u12 on the torso against leg 2, u13 on leg 3 against the torso, u23 on leg 2
  // against leg 3, each positive towards +th (clockwise)
  b.add_actuator({n("u12"), n("torso"), n("leg2"), AngleSense::Clockwise});
  b.add_actuator({n("u13"), n("leg3"), n("torso"), AngleSense::Clockwise});
  b.add_actuator({n("u23"), n("leg2"), n("leg3"), AngleSense::Clockwise});
  if (p.ankle_actuators) {
    b.add_actuator({n("ankle2"), n("leg2"), b.base_name(), AngleSense::Clockwise});
    b.add_actuator({n("ankle3"), n("leg3"), b.base_name(), AngleSense::Clockwise});
  }
}

ModelBuilder paper_biped_builder(const PaperBipedParameters& p) {
  ModelBuilder b("paper-biped", "platform");
  b.set_gravity(p.g).set_spin_radius(p.r);
  add_paper_biped(b, p);
  return b;
}

Model paper_biped(const PaperBipedParameters& p, const BaseCoordinateSpec& spin) {
  BaseCoordinateSpec s = spin;
  s.axis = BaseAxis::Spin;
  return paper_biped_builder(p).add_base_coordinate(s).build();
}

std::vector<ContactSpec> paper_double_support(double half_stance) {
  ContactSpec f2, f3;
  f2.name = "foot2";
  f2.point = "foot2";
  f2.base_point = {half_stance, 0.0};
  f3.name = "foot3";
  f3.point = "foot3";
  f3.base_point = {-half_stance, 0.0};
  return {f2, f3};
}

std::vector<ContactSpec> paper_biped_body_contacts(const PaperBipedParameters& p,
                                                   const BodyContactFriction& friction,
                                                   const std::string& prefix) {
  std::vector<ContactSpec> out;
  const auto add = [&](std::string name, std::string point, std::string surface, Vector2 at,
                       Vector2 normal, Vector2 extent, double mu) {
    ContactSpec c;
    c.name = prefix + name;
    c.point = prefix + point;
    c.surface = surface.empty() ? surface : prefix + surface;
    c.base_point = at;
    c.normal = normal;
    if (extent != Vector2::Zero()) c.extent = extent;
    c.friction_static = c.friction_kinetic = mu;
    c.mode = ContactMode::Separated;
    out.push_back(std::move(c));
  };
  add("hip", "hip", "", Vector2::Zero(), Vector2::UnitY(), Vector2::Zero(), friction.platform);
  add("head", "head", "", Vector2::Zero(), Vector2::UnitY(), Vector2::Zero(), friction.platform);
  // a link's frame: origin at the hip, +y along the link (the tangent of normal +x is -y, of -x
  // +y), so the extents cover the link from the hip to its end
  add("legs_pos", "foot2", "leg3", Vector2::Zero(), Vector2::UnitX(), {-p.l3, 0.0}, friction.limbs);
  add("legs_neg", "foot2", "leg3", Vector2::Zero(), -Vector2::UnitX(), {0.0, p.l3}, friction.limbs);
  for (const char* leg : {"2", "3"}) {
    const std::string mid = std::string("mid") + leg;
    // the torso's frame is at its centre of mass, the hip k1 below it
    add(mid + "_torso_pos", mid, "torso", {0.0, -p.k1}, Vector2::UnitX(), {-2 * p.k1, 0.0},
        friction.limbs);
    add(mid + "_torso_neg", mid, "torso", {0.0, -p.k1}, -Vector2::UnitX(), {0.0, 2 * p.k1},
        friction.limbs);
  }
  return out;
}

std::vector<ContactSpec> paper_single_support() {
  ContactSpec f2;
  f2.name = "foot2";
  f2.point = "foot2";
  f2.base_point = {0.0, 0.0};
  return {f2};
}

Eigen::VectorXd paper_double_support_pose(const PaperBipedParameters& p,
                                          double half_stance,
                                          double th1) {
  check_input(p.l2 == p.l3, "paper_biped.l3", p.l3, "the symmetric stance needs l2 == l3");
  check_input(half_stance >= 0.0 && half_stance < p.l2, "half_stance", half_stance,
              "must lie in [0, l2)");
  const double a = std::asin(half_stance / p.l2);
  const double hip_y = p.l2 * std::cos(a);
  Eigen::VectorXd q(6);
  q << p.k1 * std::sin(th1), hip_y + p.k1 * std::cos(th1), th1, std::numbers::pi - a,
      std::numbers::pi + a, 0.0;
  return q;
}

}  // namespace sepdyn
