// Model validation: every rule has a message naming the field, the value and the rule.

#include "sepdyn/model/model.hpp"

#include "support/test_models.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ModelBuilder one_link() {
  ModelBuilder b("m");
  b.add_body({.name = "link", .mass = 1.0, .inertia = 0.1, .com = {0.0, -1.0}});
  b.add_revolute("platform", "link", {0, 0}, {0, 0}, "th");
  return b;
}

void expect_error(const ModelBuilder& b, const std::string& message) {
  EXPECT_THAT([&] { b.build(); }, ThrowsMessage<InputError>(HasSubstr(message)));
}

TEST(ModelValidation, Bodies) {
  ModelBuilder b = one_link();
  b.add_body({.name = "bad", .mass = -2.0});
  expect_error(b, "model.bodies.bad.mass = -2: must be finite and >= 0 (kg)");
  b = one_link();
  b.add_body({.name = "link", .mass = 1.0});
  expect_error(b, "model.bodies[1].name = 'link': is used by another body");
  b = one_link();
  b.add_body({.name = "platform", .mass = 1.0});
  expect_error(b, "model.bodies[1].name = 'platform': is the base's name");
  b = one_link();
  b.add_body({.name = "floating", .mass = 1.0, .inertia = -1.0});
  expect_error(b, "model.bodies.floating.inertia = -1: must be finite and >= 0");
  b = one_link();
  b.add_body({.name = "orphan", .mass = 1.0});
  expect_error(b, "model.bodies.orphan = no joint: every body needs a joint");
  expect_error(ModelBuilder("empty"), "model.bodies = 0: a model needs at least one body");
}

TEST(ModelValidation, Joints) {
  ModelBuilder b = one_link();
  b.add_body({.name = "b2", .mass = 1.0});
  b.add_revolute("nowhere", "b2", {0, 0}, {0, 0}, "q2");
  expect_error(b, "model.joints[1].parent = 'nowhere': must be the base or a body joined earlier");
  b = one_link();
  b.add_revolute("platform", "link", {0, 0}, {0, 0}, "again");
  expect_error(b, "model.joints[1].child = 'link': already has a joint");
  b = one_link();
  b.add_body({.name = "b2", .mass = 1.0});
  b.add_revolute("link", "b2", {0, 0}, {0, 0}, "th");
  expect_error(b, "model.joints[1].angle = 'th': is used by another coordinate");
  b = one_link();
  b.add_revolute("platform", "ghost", {0, 0}, {0, 0}, "g");
  expect_error(b, "model.joints[1].child = 'ghost': is not a body of the model");
}

TEST(ModelValidation, BaseAndActuators) {
  ModelBuilder b = one_link();
  b.add_base_coordinate({.axis = BaseAxis::Spin, .mode = BaseMode::Dynamic, .inertia = 0.0});
  expect_error(b,
               "model.base.spin.inertia = 0: a dynamic base coordinate needs a finite inertia > 0");
  b = one_link();
  b.add_base_coordinate({.axis = BaseAxis::X});
  b.add_base_coordinate({.axis = BaseAxis::X});
  expect_error(b, "model.base.x = repeated: each base axis may appear once");
  b = one_link();
  b.add_base_coordinate(
      {.axis = BaseAxis::Tilt, .mode = BaseMode::Dynamic, .inertia = 1.0, .damping = -1.0});
  expect_error(b, "model.base.tilt.damping = -1: must be finite and >= 0");
  b = one_link();
  b.add_actuator({"t", "link", "link"});
  expect_error(b, "model.actuators[0].reaction_body = 'link': must differ from the body");
  b = one_link();
  b.add_actuator({"t", "leg"});
  expect_error(b, "model.actuators[0].body = 'leg': is not a body of the model");
  b = one_link();
  b.set_gravity(-9.81);
  expect_error(b, "model.gravity = -9.81: must be finite and >= 0");
}

TEST(ModelValidation, LookupsNameWhatIsKnown) {
  const Model m = one_link().build();
  EXPECT_THAT([&] { m.coordinate_index("phi", "controller.kp"); },
              ThrowsMessage<InputError>(
                  HasSubstr("controller.kp = 'phi': unknown coordinate of model 'm' (known: th)")));
  EXPECT_THAT([&] { m.point("toe"); },
              ThrowsMessage<InputError>(HasSubstr("point = 'toe': unknown point")));
}

TEST(Model, CoordinatesAreBodyFirstThenBase) {
  const Model m = test::feature_model();
  std::vector<std::string> names;
  for (const auto& c : m.coordinates()) names.push_back(c.name);
  EXPECT_THAT(names,
              ::testing::ElementsAre("x", "y", "th", "qa", "qb", "qc", "xb", "yb", "phib", "beta"));
  EXPECT_EQ(m.num_body_coordinates(), 6);
  EXPECT_EQ(m.spin_index(), 9);
  EXPECT_DOUBLE_EQ(m.body_mass(), 7.0 + 2.0 + 1.5 + 0.8);
}

TEST(Model, ConstantMassHoldsThePairsThatDoNotChangeWithQ) {
  // without tilt the base frame never turns: the root's x and y move every body by the same
  // constant column, so M's x-y block is the total mass and leaves the per-q pairs
  const Model still = test::feature_model(false);
  const MatrixN& C = still.constant_mass();
  const double mass = still.body_mass();
  EXPECT_DOUBLE_EQ(C(0, 0), mass);
  EXPECT_DOUBLE_EQ(C(1, 1), mass);
  EXPECT_DOUBLE_EQ(C(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(C(6, 0), mass);         // the base's xb moves every body along x too
  EXPECT_DOUBLE_EQ(C(6, 6), mass + 20.0);  // and has its own inertia
  // th turns the root and its relative child a: their rotational inertias (th's pairs vary)
  EXPECT_DOUBLE_EQ(C(2, 2), 0.9 + 0.3);
  EXPECT_TRUE(C.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().isZero(0.0));
  for (std::size_t b = 1; b < still.bodies().size(); ++b) {
    const Body& body = still.bodies()[b];
    const auto d = static_cast<int>(body.dependencies.size());
    // x, y, xb, yb: 4 translations, 10 constant pairs of the d (d + 1) / 2
    EXPECT_EQ(static_cast<int>(body.mass_pairs.size()), d * (d + 1) / 2 - 10) << body.name;
  }
  // a tilting base turns every translation: nothing but inertias is constant
  const Model tilting = test::feature_model(true);
  EXPECT_DOUBLE_EQ(tilting.constant_mass()(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(tilting.constant_mass()(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(tilting.constant_mass()(2, 2), 0.9 + 0.3);
}

}  // namespace
}  // namespace sepdyn
