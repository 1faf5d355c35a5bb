// The sagittal human model (model/human.hpp): its anthropometry against Winter's table, quiet
// stance's force and moment balance on the heel and toe, and the knee's stop as a unilateral
// joint limit that holds a torque pushing the knee into hyperextension.

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/model/human.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kFile = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/human-sagittal.yaml";

Eigen::VectorXd row_coordinates(const Model& m, const Trajectory& tr, std::size_t row, bool rates) {
  Eigen::VectorXd v(m.num_coordinates());
  for (int k = 0; k < m.num_coordinates(); ++k)
    v[k] = tr.at(row, m.coordinates()[k].name + (rates ? "d" : ""));
  return v;
}

// Winter's fractions, written out again: mass / M, length / H, centre of mass from the lower end
TEST(HumanModel, MatchesWintersTable) {
  for (const double H : {1.5, 1.8, 2.0}) {
    const double M = 70.0;
    const Scenario s = load_scenario(kFile, {"model.parameters.height=" + std::to_string(H),
                                             "model.parameters.mass=" + std::to_string(M)})
                           .scenario;
    const Model& m = s.system->model();
    double total = 0.0;
    for (std::size_t b = 1; b < m.bodies().size(); ++b) total += m.bodies()[b].mass;
    EXPECT_NEAR(total, M, 1e-9);
    EXPECT_NEAR(m.bodies()[m.body_index("hat")].mass, 0.678 * M, 1e-12);
    EXPECT_NEAR(m.bodies()[m.body_index("thigh")].mass, 2 * 0.100 * M, 1e-12);
    EXPECT_NEAR(m.bodies()[m.body_index("shank")].mass, 2 * 0.0465 * M, 1e-12);
    EXPECT_NEAR(m.bodies()[m.body_index("foot")].mass, 2 * 0.0145 * M, 1e-12);
    // the thigh's inertia: m (0.323 L)^2 about its centre of mass, L = 0.245 H
    const double L = 0.245 * H;
    EXPECT_NEAR(m.bodies()[m.body_index("thigh")].inertia, 0.2 * M * std::pow(0.323 * L, 2), 1e-12);
    // upright (every angle 0): the head at H, the centre of mass at Winter's fractions
    Data data(m);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_coordinates());
    forward_kinematics(m, data, q, q);
    const auto head = std::find_if(m.points().begin(), m.points().end(),
                                   [](const Point& p) { return p.name == "head"; });
    ASSERT_NE(head, m.points().end());
    const Vector2 top = point_position(data, head->body, head->local);
    EXPECT_NEAR(top.y(), H, 1e-12);
    const double ankle = 0.039 * H, knee = ankle + 0.246 * H, hip = knee + 0.245 * H;
    const double com_y =
        (2 * 0.0145 * 0.5 * ankle + 2 * 0.0465 * (ankle + 0.567 * 0.246 * H) +
         2 * 0.100 * (knee + 0.567 * 0.245 * H) + 0.678 * (hip + 0.626 * 0.288 * H));
    EXPECT_NEAR(centre_of_mass(m, data).y(), com_y, 1e-12);
    EXPECT_NEAR(com_y / H, 0.57, 0.02);  // standing centre of mass near 57 % of height
  }
}

// at rest on a still platform the heel and toe carry the weight, and the centre of pressure is
// below the centre of mass
TEST(HumanModel, QuietStanceBalancesForcesAndMoments) {
  const SimulationResult r =
      run(load_scenario(kFile, {"base.x.profile.to=0", "simulation.end_time=30"}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty());
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  // settled to 1e-7 of the weight
  EXPECT_NEAR(tr.at(last, "heel.normal") + tr.at(last, "toe.normal"), 75.0 * 9.81, 1e-4);
  EXPECT_NEAR(tr.at(last, "heel.shear") + tr.at(last, "toe.shear"), 0.0, 1e-4);
  EXPECT_NEAR(tr.at(last, "foot.cop"), tr.at(last, "com_x"), 1e-6);
  EXPECT_NEAR(tr.at(last, "xcom"), tr.at(last, "com_x"), 1e-6);
  EXPECT_GT(tr.at(last, "foot.cop_margin"), 0.02);
}

// a knee torque pushing into hyperextension: the knee stops at its limit, and the stop's torque
// (its force times its 0.05 m lever) balances the torque and the weight above the knee
TEST(HumanModel, TheKneeStopHoldsHyperextension) {
  const ScenarioFile f = load_scenario(
      kFile, {"base.x.profile.to=0", "simulation.end_time=20", "controller.gains[1].kp=0",
              "controller.gains[1].kd=0", "controller.offset={knee_torque: -30}"});
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  bool touched = false;
  for (const ContactEvent& e : r.events) {
    if (e.contact != "knee_stop") continue;
    touched = true;
    EXPECT_NE(e.to, ContactMode::Stuck);  // frictionless: it slides, never sticks
  }
  EXPECT_TRUE(touched);
  const Trajectory& tr = r.trajectory;
  // never past the stop but for the constraint's drift (Baumgarte's, at the tolerances)
  for (std::size_t i = 0; i < tr.num_rows(); ++i) EXPECT_GT(tr.at(i, "knee"), -1e-5);
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "knee"), 0.0, 1e-5);
  const Model& m = f.scenario.system->model();
  Data data(m);
  forward_kinematics(m, data, row_coordinates(m, tr, last, false),
                     row_coordinates(m, tr, last, true));
  const double knee_x = data.bodies[m.body_index("thigh")].origin.x();
  double gravity_moment = 0.0;  // of the thigh and trunk about the knee, counter-clockwise
  for (const char* b : {"thigh", "hat"}) {
    const auto& body = data.bodies[m.body_index(b)];
    gravity_moment -= m.bodies()[m.body_index(b)].mass * 9.81 * (body.com.x() - knee_x);
  }
  const double stop = 0.05 * tr.at(last, "knee_stop.normal");
  EXPECT_GT(stop, 1.0);
  EXPECT_NEAR(stop + tr.at(last, "knee_torque") + gravity_moment, 0.0, 1e-4);
}

// a frictionless stop never sticks (its tangential row would duplicate the knee joint and make
// the constraints singular): a taller, heavier person under the same gains bends onto it
TEST(HumanModel, TheStopSlidesWhereAStuckOneWouldBeSingular) {
  const SimulationResult r = run(
      load_scenario(kFile, {"model.parameters.height=2.0", "model.parameters.mass=90"}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  int stops = 0;
  for (const ContactEvent& e : r.events) {
    if (e.contact != "knee_stop") continue;
    ++stops;
    EXPECT_NE(e.to, ContactMode::Stuck);
  }
  EXPECT_GT(stops, 0);
}

TEST(HumanModel, RefusesAnthropometryOutsideTheTable) {
  EXPECT_THAT([] { load_scenario(kFile, {"model.parameters.height=2.5"}); },
              ThrowsMessage<InputError>(HasSubstr("parameters.height")));
  EXPECT_THAT([] { load_scenario(kFile, {"model.parameters.mass=15"}); },
              ThrowsMessage<InputError>(HasSubstr("parameters.mass")));
  EXPECT_THAT([] { load_scenario(kFile, {"model.parameters.heigth=1.7"}); },
              ThrowsMessage<InputError>(HasSubstr("heigth")));
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

const std::string kFrontal =
    std::string(SEPDYN_SOURCE_DIR) + "/examples/standing/human-frontal.yaml";

// the frontal model: Winter's masses, two legs of thigh and shank, and on a still platform each
// foot carries half the weight at its centre
TEST(HumanFrontal, StandsOnBothFeetWithHalfTheWeightEach) {
  const ScenarioFile f =
      load_scenario(kFrontal, {"base.tilt.profile.to=0", "simulation.end_time=1"});
  const Model& m = f.scenario.system->model();
  double total = 0.0;
  for (std::size_t b = 1; b < m.bodies().size(); ++b) total += m.bodies()[b].mass;
  EXPECT_NEAR(total, 75.0, 1e-9);
  EXPECT_NEAR(m.bodies()[m.body_index("left_leg")].mass, (0.100 + 0.0465) * 75.0, 1e-12);
  const SimulationResult r = run(f.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty());
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    EXPECT_NEAR(tr.at(last, s + "_lateral.normal") + tr.at(last, s + "_medial.normal"),
                75.0 * 9.81 / 2, 1e-6)
        << side;
    EXPECT_NEAR(std::abs(tr.at(last, s + "_foot.cop")), 0.05 * 1.8, 1e-9) << side;  // the hip
  }
}

// rolled 2 degrees: both feet stay flat, the weight shifts downhill, and at rest the centre of
// pressure is the foot of the line of gravity through the centre of mass
TEST(HumanFrontal, ARollShiftsTheWeightDownhill) {
  const SimulationResult r = run(load_scenario(kFrontal, {}).scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty());
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  const double left = tr.at(last, "left_lateral.normal") + tr.at(last, "left_medial.normal");
  const double right = tr.at(last, "right_lateral.normal") + tr.at(last, "right_medial.normal");
  // the base tilts, so the supports' normals carry the weight's normal component
  EXPECT_NEAR(left + right, 75.0 * 9.81 * std::cos(0.035), 1e-3);
  EXPECT_GT(left, 1.5 * right);
  EXPECT_NEAR(tr.at(last, "cop_x"), tr.at(last, "xcom"), 1e-4);
}

}  // namespace
}  // namespace sepdyn
