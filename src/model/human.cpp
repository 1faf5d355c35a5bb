#include "sepdyn/model/human.hpp"

#include <cmath>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

// Winter's Table 4.1: mass / body mass, centre of mass from the proximal end / length, radius of
// gyration about the centre of mass / length; lengths / height (thigh and shank from the same
// table's segment-length figure: 0.245 H and 0.246 H)
constexpr double kFootMass = 0.0145, kFootGyration = 0.475;
constexpr double kShankMass = 0.0465, kShankCom = 0.433, kShankGyration = 0.302,
                 kShankLength = 0.246;
constexpr double kThighMass = 0.100, kThighCom = 0.433, kThighGyration = 0.323,
                 kThighLength = 0.245;
// HAT: greater trochanter to the shoulder joint, 0.818 H - 0.530 H
constexpr double kHatMass = 0.678, kHatCom = 0.626, kHatGyration = 0.496, kHatLength = 0.288;
// the foot: the ankle 0.039 H above the sole, heel 0.0333 H behind and toe 0.0833 H ahead of it
// (0.07, 0.06 and 0.15 m at 1.8 m, as in gait2d)
constexpr double kAnkleHeight = 0.039, kHeel = 0.06 / 1.8, kToe = 0.15 / 1.8;
// the knee stop's lever: its force is the limit's torque over it (any length gives the same
// motion)
constexpr double kKneeLever = 0.05;

Segment segment(double mass, double length, double com_from_proximal, double gyration) {
  Segment s;
  s.mass = mass;
  s.length = length;
  s.com_from_distal = (1.0 - com_from_proximal) * length;
  const double r = gyration * length;
  s.inertia = mass * r * r;
  return s;
}

}  // namespace

SagittalBody human_sagittal_segments(const HumanParameters& p, const std::string& field) {
  check_input(std::isfinite(p.height) && p.height >= 1.0 && p.height <= 2.2, field + ".height",
              p.height, "must be in [1.0, 2.2] m (the anthropometric table's range)");
  check_input(std::isfinite(p.mass) && p.mass >= 20.0 && p.mass <= 200.0, field + ".mass", p.mass,
              "must be in [20, 200] kg (the anthropometric table's range)");
  const double H = p.height, M = p.mass;
  SagittalBody s;
  s.ankle_height = kAnkleHeight * H;
  s.heel = kHeel * H;
  s.toe = kToe * H;
  // two of each leg segment, lumped; the foot's length from the ankle to the toe, its centre of
  // mass halfway (Winter: 0.50 of ankle to the second metatarsal head), at half the ankle height
  s.foot = segment(2 * kFootMass * M, s.toe, 0.5, kFootGyration);
  s.foot_com = {0.5 * s.toe, 0.5 * s.ankle_height};
  s.shank = segment(2 * kShankMass * M, kShankLength * H, kShankCom, kShankGyration);
  s.thigh = segment(2 * kThighMass * M, kThighLength * H, kThighCom, kThighGyration);
  s.hat = segment(kHatMass * M, kHatLength * H, 1.0 - kHatCom, kHatGyration);  // from the hip
  s.head_above_hip = H - s.ankle_height - s.shank.length - s.thigh.length;
  return s;
}

void add_human_sagittal(ModelBuilder& b, const HumanParameters& p, const std::string& prefix) {
  const SagittalBody s = human_sagittal_segments(p);
  const auto n = [&](const char* name) { return prefix + name; };
  // each segment's frame at its lower joint (the foot's on the sole below the ankle), y along it
  b.add_body(
      {.name = n("foot"), .mass = s.foot.mass, .inertia = s.foot.inertia, .com = s.foot_com});
  b.add_body({.name = n("shank"),
              .mass = s.shank.mass,
              .inertia = s.shank.inertia,
              .com = {0.0, s.shank.com_from_distal}});
  b.add_body({.name = n("thigh"),
              .mass = s.thigh.mass,
              .inertia = s.thigh.inertia,
              .com = {0.0, s.thigh.com_from_distal}});
  b.add_body({.name = n("hat"),
              .mass = s.hat.mass,
              .inertia = s.hat.inertia,
              .com = {0.0, s.hat.com_from_distal}});
  const AngleOptions relative{AngleReference::Relative, AngleSense::CounterClockwise, 0.0};
  b.add_floating(n("foot"), n("foot_x"), n("foot_y"), n("foot_angle"));
  b.add_revolute(n("foot"), n("shank"), {0.0, s.ankle_height}, Vector2::Zero(), n("ankle"),
                 relative);
  b.add_revolute(n("shank"), n("thigh"), {0.0, s.shank.length}, Vector2::Zero(), n("knee"),
                 relative);
  b.add_revolute(n("thigh"), n("hat"), {0.0, s.thigh.length}, Vector2::Zero(), n("hip"), relative);
  b.add_point(n("heel"), n("foot"), {-s.heel, 0.0});
  b.add_point(n("toe"), n("foot"), {s.toe, 0.0});
  b.add_point(n("ankle"), n("shank"), Vector2::Zero());
  b.add_point(n("knee"), n("thigh"), Vector2::Zero());
  b.add_point(n("hip"), n("hat"), Vector2::Zero());
  b.add_point(n("head"), n("hat"), {0.0, s.head_above_hip});
  // the knee's stop: a point on the thigh a lever ahead of the knee, against a plane of the
  // shank through the knee; its gap is lever sin(knee - limit) (docs/human.md)
  b.add_point(n("knee_stop"), n("thigh"), {kKneeLever, 0.0});
  if (p.joint_actuators) {
    b.add_actuator({n("ankle_torque"), n("shank"), n("foot"), AngleSense::CounterClockwise});
    b.add_actuator({n("knee_torque"), n("thigh"), n("shank"), AngleSense::CounterClockwise});
    b.add_actuator({n("hip_torque"), n("hat"), n("thigh"), AngleSense::CounterClockwise});
  }
}

std::vector<ContactSpec> human_sagittal_contacts(const HumanParameters& p,
                                                 const std::string& prefix) {
  const SagittalBody s = human_sagittal_segments(p);
  std::vector<ContactSpec> out;
  for (const auto& [name, x] : {std::pair{"heel", -s.heel}, std::pair{"toe", s.toe}}) {
    ContactSpec c;
    c.name = prefix + name;
    c.point = prefix + name;
    c.base_point = {x, 0.0};
    c.friction_static = c.friction_kinetic = p.friction;
    out.push_back(std::move(c));
  }
  ContactSpec stop;
  stop.name = prefix + "knee_stop";
  stop.point = prefix + "knee_stop";
  stop.surface = prefix + "shank";
  stop.base_point = {0.0, s.shank.length};
  stop.normal = {-std::sin(p.knee_limit), std::cos(p.knee_limit)};
  stop.friction_static = stop.friction_kinetic = 0.0;
  stop.mode = ContactMode::Separated;
  out.push_back(std::move(stop));
  return out;
}

namespace {

constexpr double kHipHalfWidth = 0.05, kFootHalfWidth = 0.0275;  // of the height

// thigh and shank as one straight leg: mass, centre of mass above the ankle, inertia about it
Segment frontal_leg(const SagittalBody& s) {
  const double ms = s.shank.mass / 2, mt = s.thigh.mass / 2;
  const double cs = s.shank.com_from_distal, ct = s.shank.length + s.thigh.com_from_distal;
  Segment leg;
  leg.mass = ms + mt;
  leg.length = s.shank.length + s.thigh.length;
  leg.com_from_distal = (ms * cs + mt * ct) / leg.mass;
  leg.inertia = s.shank.inertia / 2 + ms * std::pow(cs - leg.com_from_distal, 2) +
                s.thigh.inertia / 2 + mt * std::pow(ct - leg.com_from_distal, 2);
  return leg;
}

}  // namespace

double human_frontal_standing_height(const HumanParameters& p) {
  const SagittalBody s = human_sagittal_segments(p);
  return s.ankle_height + s.shank.length + s.thigh.length;
}

void add_human_frontal(ModelBuilder& b, const HumanParameters& p, const std::string& prefix) {
  const SagittalBody s = human_sagittal_segments(p);
  const Segment leg = frontal_leg(s);
  const double hip = kHipHalfWidth * p.height;
  const auto n = [&](const std::string& name) { return prefix + name; };
  const AngleOptions relative{AngleReference::Relative, AngleSense::CounterClockwise, 0.0};
  // the trunk's frame at the midpoint of the hip joints; a leg's at its hip, pointing down; a
  // foot's on its sole below the ankle
  b.add_body({.name = n("trunk"),
              .mass = s.hat.mass,
              .inertia = s.hat.inertia,
              .com = {0.0, s.hat.com_from_distal}});
  // its coordinates place the trunk's point on the ground between the feet when standing, so
  // that the standing pose is all zeros
  b.add_floating(n("trunk"), n("trunk_x"), n("trunk_y"), n("trunk_angle"),
                 {0.0, -human_frontal_standing_height(p)});
  b.add_point(n("head"), n("trunk"), {0.0, s.head_above_hip});
  for (const auto& [side, sign] :
       {std::pair{std::string("left"), 1.0}, std::pair{std::string("right"), -1.0}}) {
    const std::string legn = n(side + "_leg"), foot = n(side + "_foot");
    b.add_body({.name = legn,
                .mass = leg.mass,
                .inertia = leg.inertia,
                .com = {0.0, -(leg.length - leg.com_from_distal)}});
    b.add_revolute(n("trunk"), legn, {sign * hip, 0.0}, Vector2::Zero(), n(side + "_hip"),
                   relative);
    b.add_body({.name = foot,
                .mass = s.foot.mass / 2,
                .inertia = s.foot.inertia / 2,
                .com = {0.0, 0.5 * s.ankle_height}});
    b.add_revolute(legn, foot, {0.0, -leg.length}, {0.0, s.ankle_height}, n(side + "_ankle"),
                   relative);
    const double w = kFootHalfWidth * p.height;
    b.add_point(n(side + "_lateral"), foot, {sign * w, 0.0});
    b.add_point(n(side + "_medial"), foot, {-sign * w, 0.0});
    if (p.joint_actuators) {
      b.add_actuator({n(side + "_hip_torque"), legn, n("trunk"), AngleSense::CounterClockwise});
      b.add_actuator({n(side + "_ankle_torque"), foot, legn, AngleSense::CounterClockwise});
    }
  }
}

std::vector<ContactSpec> human_frontal_contacts(const HumanParameters& p,
                                                const std::string& prefix) {
  const double hip = kHipHalfWidth * p.height, w = kFootHalfWidth * p.height;
  std::vector<ContactSpec> out;
  for (const auto& [side, sign] :
       {std::pair{std::string("left"), 1.0}, std::pair{std::string("right"), -1.0}}) {
    for (const auto& [edge, at] : {std::pair{std::string("_lateral"), sign * (hip + w)},
                                   std::pair{std::string("_medial"), sign * (hip - w)}}) {
      ContactSpec c;
      c.name = prefix + side + edge;
      c.point = prefix + side + edge;
      c.base_point = {at, 0.0};
      c.friction_static = c.friction_kinetic = p.friction;
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace sepdyn
