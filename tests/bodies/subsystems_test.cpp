// Several subsystems coupled only by contact, against closed forms: the block sliding on a cart
// (Coulomb friction between two free bodies, momentum conserved, the stick time and common speed
// by hand), and the scenario rules of subsystems and their root joints.

#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/io/summary.hpp"
#include "sepdyn/model/paper_biped.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kG = 9.81, kMu = 0.3, kBlock = 1.0, kCart = 4.0, kV0 = 2.0;

ScenarioFile block_on_cart(const std::vector<std::string>& sets = {}) {
  return load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/block-on-cart.yaml",
                       sets);
}

// friction mu m g decelerates the block and accelerates the cart: the relative speed falls at
// mu g (1 + m/M) until it is zero, then both move at the momentum's speed
TEST(BlockOnCart, SticksWhenFrictionHasEqualisedTheSpeeds) {
  const ScenarioFile file = block_on_cart();
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  const double t_stick = kV0 / (kMu * kG * (1 + kBlock / kCart));
  const double v_common = kBlock * kV0 / (kBlock + kCart);
  ASSERT_EQ(r.events.size(), 2u);  // both corners stick at once
  for (const ContactEvent& e : r.events) {
    EXPECT_EQ(e.kind, EventKind::Stick);
    EXPECT_NEAR(e.time, t_stick, 1e-7);
  }
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "xkd"), v_common, 1e-9);
  EXPECT_NEAR(tr.at(last, "xcd"), v_common, 1e-9);
  // the slide: the relative distance v0^2 / (2 a_rel), then none
  const double slide = kV0 * kV0 / (2 * kMu * kG * (1 + kBlock / kCart));
  EXPECT_NEAR(tr.at(last, "xk") - tr.at(last, "xc"), slide, 1e-7);
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, 0);
    // no external horizontal force: the momentum stays m v0
    EXPECT_NEAR(kBlock * tr.at(i, "xkd") + kCart * tr.at(i, "xcd"), kBlock * kV0, 1e-9) << t;
    const double nr = tr.at(i, "rear.normal"), nf = tr.at(i, "front.normal");
    EXPECT_NEAR(nr + nf, kBlock * kG, 1e-8) << t;
    if (t < t_stick - 1e-6) {
      // sliding: the friction at the bottom face tips the block forward, so moment balance about
      // its centre loads the front corner: nf - nr = mu (nf + nr); the shears are -mu N each
      EXPECT_NEAR(nf - nr, kMu * kBlock * kG, 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "rear.shear"), -kMu * nr, 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "front.shear"), -kMu * nf, 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "xcd"), kMu * kG * kBlock / kCart * t, 1e-8) << t;
    } else if (t > t_stick + 1e-6) {
      // riding together at constant speed: no shear, the weight shared equally. Two stuck
      // corners hold one slip twice (statically indeterminate): the least-norm shears. (The
      // drift stabilisation's correction of the stick's micro-metre offsets decays from 1e-6 N)
      EXPECT_NEAR(nr, nf, 1e-5) << t;
      EXPECT_NEAR(tr.at(i, "rear.shear"), 0.0, 1e-5) << t;
    }
  }
  // friction turned the kinetic energy lost into heat: 1/2 m v0^2 - 1/2 (m + M) v^2 = 1.6 J
  const double lost = 0.5 * kBlock * kV0 * kV0 - 0.5 * (kBlock + kCart) * v_common * v_common;
  EXPECT_NEAR(tr.at(last, "friction_dissipation"), lost, 1e-7);
  EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-7);
  // the summary names both bodies of every contact
  const nlohmann::json summary = make_summary(file, r);
  EXPECT_EQ(summary["contacts"]["rear"]["body"], "block");
  EXPECT_EQ(summary["contacts"]["rear"]["surface"], "cart");
}

// the same block on a cart that cannot move (its rail welded: type fixed) stops at mu g
TEST(BlockOnCart, OnAWeldedCartTheBlockStopsAtMuG) {
  const ScenarioFile file =
      block_on_cart({"subsystems[0].joints[0]={type: fixed, child: cart, at: [0, 0]}"});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_FALSE(r.events.empty());
  EXPECT_NEAR(r.events[0].time, kV0 / (kMu * kG), 1e-7);
  EXPECT_EQ(file.scenario.system->model().num_coordinates(), 3);  // the block's alone
}

std::string described(const std::string& cart_joint, const std::string& extra = "") {
  return R"(name: t
subsystems:
  - name: cart
    bodies: [{name: cart, mass: 4}]
    joints: [)" +
         cart_joint + R"(]
  - name: block
    bodies: [{name: block, mass: 1, inertia: 0.01}]
    joints: [{type: floating, child: block, coordinates: [xk, yk, thk]}]
    points: [{name: p, body: block, at: [0, -0.1]}]
)" + extra +
         R"(initial: {q: {yk: 0.1}}
simulation: {end_time: 0.1}
)";
}

void expect_error(const std::string& text, const std::string& message) {
  EXPECT_THAT([&] { parse_scenario(text, "case.yaml"); },
              ThrowsMessage<InputError>(HasSubstr(message)));
}

TEST(SubsystemErrors, EachNamesTheFieldAndTheRule) {
  const std::string rail = "{type: floating, child: cart, coordinates: {x: xc}}";
  EXPECT_NO_THROW(parse_scenario(described(rail), "case.yaml"));
  expect_error(described(rail) + "model: {builtin: paper-biped}\n",
               "model = given: give `model` or `subsystems`, not both");
  std::string twice = described(rail);
  twice.replace(twice.find("- name: block"), 13, "- name: cart");
  expect_error(twice, "subsystems[1].name = cart: is the name of another subsystem");
  std::string massless = described(rail);
  massless.replace(massless.find("mass: 4"), 7, "mass: 0");
  expect_error(massless,
               "model.bodies.cart = mass 0: the subsystem rooted at cart moves but has "
               "no mass or inertia");
  expect_error(described("{type: fixed, child: cart, coordinates: [a, b, c]}"),
               "coordinates = given: a fixed joint has none");
  expect_error(described("{type: floating, child: cart, coordinates: {}}"),
               "name at least one of x, y, angle (or use type: fixed)");
  expect_error(described("{type: floating, child: cart, coordinates: [a, b, c], at: [0, 1]}"),
               "at = given: only a joint with fixed coordinates takes one");
  expect_error(described("{type: floating, child: cart, parent: block, coordinates: {x: xc}}"),
               "parent = given: a floating joint joins its child to the base");
  expect_error(described(rail, "contacts: [{name: p, surface: wagon, at: [0, 0]}]\n"), "wagon");
  // a massless cart welded to the world does not move: allowed
  std::string welded = described("{type: fixed, child: cart}");
  welded.replace(welded.find("mass: 4"), 7, "mass: 0");
  EXPECT_NO_THROW(parse_scenario(welded, "case.yaml"));
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// the moment of inertia about the spin axis of one paper biped at a sample: sum m rho^2 + I over
// its three links (isotropic links, docs/paper-biped.md), rho = r + x of each centre of mass
double biped_axis_inertia(const Trajectory& tr, std::size_t row, const std::string& prefix) {
  const PaperBipedParameters p;
  const double x = tr.at(row, prefix + "x"), th1 = tr.at(row, prefix + "th1");
  const double hip = x - p.k1 * std::sin(th1);
  const double rho1 = p.r + x, rho2 = p.r + hip + p.k2 * std::sin(tr.at(row, prefix + "th2")),
               rho3 = p.r + hip + p.k3 * std::sin(tr.at(row, prefix + "th3"));
  return p.m1 * rho1 * rho1 + p.m2 * rho2 * rho2 + p.m3 * rho3 * rho3 + p.I1 + p.I2 + p.I3;
}

// two built-in bipeds as two subsystems on one dynamic platform: nothing but the servo turns
// the axis, so its load is the rate of the whole angular momentum about it,
// d/dt ((I_p + I_1 + I_2) betad), each rider's inertia from its own coordinates; rider 2's share
// is a quarter of the bodies'
TEST(TwoRiders, TheServoCarriesBothRidersAngularMomentum) {
  const ScenarioFile file =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/two-riders.yaml");
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_TRUE(r.events.empty());  // all four feet hold
  const Trajectory& tr = r.trajectory;
  const double platform = 200.0, dt = 0.01;
  const auto momentum = [&](std::size_t row, bool second) {
    const double bodies = biped_axis_inertia(tr, row, "rider1/") +
                          (second ? biped_axis_inertia(tr, row, "rider2/") : 0.0);
    return (platform + bodies) * tr.at(row, "betad");
  };
  for (const double t : {2.5, 5.0, 7.5}) {
    const auto row = static_cast<std::size_t>(std::lround(t / dt));
    ASSERT_NEAR(tr.at(row, 0), t, 1e-9);
    const double rate = (momentum(row + 1, true) - momentum(row - 1, true)) / (2 * dt);
    EXPECT_NEAR(tr.at(row, "base.beta.drive"), rate, 1e-3 * std::abs(rate)) << t;
    // without rider 2's part the load would be a fifth lower
    const double without = (momentum(row + 1, false) - momentum(row - 1, false)) / (2 * dt);
    EXPECT_GT(rate - without, 0.15 * rate) << t;
  }
  // rider 1 at the end of the ramp stands as in case 1 (betad = 1 rad/s, docs/paper-cases.md)
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "betad"), 1.0, 1e-3);
  EXPECT_NEAR(tr.at(last, "rider1/foot2.normal"), 501.0, 1.0);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// a disc (I = m R^2 / 2) on a platform tilted by a: rolling, it accelerates at 2/3 g sin(a)
// with its rim at rest on the surface (x + R theta = 0) and needs tan(a) / 3 of friction; with
// less, it skids from the start at g (sin a - mu cos a), spun up at mu m g cos(a) R / I
TEST(Wheel, RollsOrSkidsAsTheClosedFormsSay) {
  const double a = 0.2, R = 0.3, m = 2.0, I = m * R * R / 2, g = 9.81;
  const std::string path = std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/wheel.yaml";
  {
    const ScenarioFile file = load_scenario(path);
    const SimulationResult r = run(file.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    EXPECT_TRUE(r.events.empty());
    const Trajectory& tr = r.trajectory;
    const double accel = -g * std::sin(a) / (1 + I / (m * R * R));
    for (std::size_t i = 0; i < tr.num_rows(); ++i) {
      const double t = tr.at(i, 0);
      EXPECT_NEAR(tr.at(i, "xw"), 0.5 * accel * t * t, 1e-9) << t;
      EXPECT_NEAR(tr.at(i, "xw") + R * tr.at(i, "thw"), 0.0, 1e-9) << t;
      EXPECT_NEAR(tr.at(i, "rim.shear") / tr.at(i, "rim.normal"), std::tan(a) / 3, 1e-9) << t;
      EXPECT_NEAR(tr.at(i, "rim.normal"), m * g * std::cos(a), 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "energy"), tr.at(0, "energy"), 1e-8) << t;  // rolling loses nothing
    }
  }
  const double mu = 0.05;
  const ScenarioFile file =
      load_scenario(path, {"contacts[0].friction_static=" + std::to_string(mu)});
  const SimulationResult r = run(file.scenario);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_TRUE(r.events[0].at_start);
  EXPECT_EQ(r.events[0].kind, EventKind::SlipOnset);
  const Trajectory& tr = r.trajectory;
  const std::size_t last = tr.num_rows() - 1;
  const double t = tr.at(last, 0);
  EXPECT_NEAR(tr.at(last, "xw"), -0.5 * g * (std::sin(a) - mu * std::cos(a)) * t * t, 1e-9);
  EXPECT_NEAR(tr.at(last, "thw"), 0.5 * mu * m * g * std::cos(a) * R / I * t * t, 1e-9);
  EXPECT_GT(tr.at(last, "friction_dissipation"), 0.0);
  EXPECT_NEAR(tr.at(last, "energy_residual"), 0.0, 1e-8);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// A block (1 kg, 0.2 m square, mu = 0.3) on a cart whose rail coordinate xc is driven:
// `drive` is the cart joint's drive map.
std::string driven_cart(const std::string& drive, double cart_mass = 4.0) {
  std::ostringstream s;
  s.precision(17);
  s << "name: conveyor\n"
       "subsystems:\n"
       "  - name: cart\n"
       "    bodies: [{name: cart, mass: "
    << cart_mass << ", inertia: " << (cart_mass > 0 ? 1.4 : 0.0)
    << "}]\n"
       "    joints: [{type: floating, child: cart, coordinates: {x: xc}, at: [0, 0],\n"
       "              drive: "
    << drive
    << "}]\n"
       "  - name: block\n"
       "    bodies: [{name: block, mass: 1, inertia: (0.2^2 + 0.2^2) / 12}]\n"
       "    joints: [{type: floating, child: block, coordinates: [xk, yk, thk]}]\n"
       "    points: [{name: rear, body: block, at: [-0.1, -0.1]},\n"
       "             {name: front, body: block, at: [0.1, -0.1]}]\n"
       "contacts:\n"
       "  - {name: rear, surface: cart, at: [-0.1, 0], extent: [-0.9, 1.1], friction_static: "
       "0.3}\n"
       "  - {name: front, surface: cart, at: [0.1, 0], extent: [-1.1, 0.9], friction_static: "
       "0.3}\n"
       "initial: {q: {xk: 0, yk: 0.1}}\n"
       "simulation: {end_time: 1, output_interval: 0.01, integrator: cvode-bdf, rtol: 1e-10, "
       "atol: 1e-12}\n";
  return s.str();
}

std::string accelerating(double a) {
  std::ostringstream s;
  s.precision(17);
  s << "{xc: {mode: prescribed, profile: {type: polynomial, coefficients: [0, 0, " << a / 2
    << "]}}}";
  return s.str();
}

// a cart prescribed at constant acceleration a: below mu g the block rides along, held by a
// shear m a, and the cart's drive supplies (M + m) a; above it the block slides back, pushed
// forward by mu m g, and the drive supplies M a + mu m g
TEST(DrivenCoordinates, APrescribedCartCarriesOrLosesItsBlockAsNewtonSays) {
  for (const double a : {1.0, 4.0}) {
    // examples/bodies/conveyor.yaml is the sliding one
    const ScenarioFile file =
        load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/bodies/conveyor.yaml",
                      {"subsystems[0].joints[0].drive.xc.profile.coefficients=[0, 0, " +
                       std::to_string(a / 2) + "]"});
    EXPECT_EQ(file.scenario.system->dynamic_coordinates().size(), 3u) << "xc is not integrated";
    const SimulationResult r = run(file.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const Trajectory& tr = r.trajectory;
    const bool slides = a > kMu * kG;
    for (std::size_t i = 1; i < tr.num_rows(); ++i) {
      const double t = tr.at(i, 0);
      EXPECT_NEAR(tr.at(i, "xc"), 0.5 * a * t * t, 1e-12) << t;
      const double shear = tr.at(i, "rear.shear") + tr.at(i, "front.shear");
      const double block_acceleration = slides ? kMu * kG : a;
      EXPECT_NEAR(shear, kBlock * block_acceleration, 1e-7) << a << " at " << t;
      EXPECT_NEAR(tr.at(i, "rear.normal") + tr.at(i, "front.normal"), kBlock * kG, 1e-7);
      EXPECT_NEAR(tr.at(i, "xk") - tr.at(i, "xc"), 0.5 * (block_acceleration - a) * t * t, 1e-7);
      EXPECT_NEAR(tr.at(i, "xc.drive"), kCart * a + kBlock * block_acceleration, 1e-7) << t;
    }
    const nlohmann::json summary = make_summary(file, r);
    EXPECT_NEAR(summary["drives"]["xc"]["peak_drive"].get<double>(),
                kCart * a + kBlock * (slides ? kMu * kG : a), 1e-7);
  }
}

// the base is one such subsystem: a block on the base moved by base.x, and the same block on a
// massless cart whose xc is prescribed with the same profile, give the same forces and the same
// motion (the block's base-frame coordinates plus xb are its world ones)
TEST(DrivenCoordinates, AMasslessPrescribedCartIsTheBaseMovedByItsProfile) {
  const double a = 4.0;
  const ScenarioFile cart = parse_scenario(driven_cart(accelerating(a), 0.0), "cart.yaml");
  std::string on_base = driven_cart("{}");
  const std::string cart_entry =
      on_base.substr(on_base.find("  - name: cart"),
                     on_base.find("  - name: block") - on_base.find("  - name: cart"));
  on_base.erase(on_base.find(cart_entry), cart_entry.size());
  for (std::size_t at; (at = on_base.find("surface: cart, ")) != std::string::npos;)
    on_base.erase(at, std::string("surface: cart, ").size());
  std::ostringstream base;
  base.precision(17);
  base << "base: {x: {mode: prescribed, profile: {type: polynomial, coefficients: [0, 0, " << a / 2
       << "]}}}\n";
  on_base += base.str();
  const ScenarioFile platform = parse_scenario(on_base, "base.yaml");
  const SimulationResult rc = run(cart.scenario), rb = run(platform.scenario);
  ASSERT_TRUE(rc.completed) << rc.error;
  ASSERT_TRUE(rb.completed) << rb.error;
  ASSERT_EQ(rc.trajectory.num_rows(), rb.trajectory.num_rows());
  ASSERT_EQ(rc.events.size(), rb.events.size());
  for (std::size_t e = 0; e < rc.events.size(); ++e)
    EXPECT_NEAR(rc.events[e].time, rb.events[e].time, 1e-10);
  for (std::size_t i = 0; i < rc.trajectory.num_rows(); ++i) {
    const double t = rc.trajectory.at(i, 0);
    EXPECT_NEAR(rc.trajectory.at(i, "xk"), rb.trajectory.at(i, "xk") + rb.trajectory.at(i, "xb"),
                1e-10)
        << t;
    for (const char* column :
         {"yk", "thk", "rear.shear", "front.shear", "rear.normal", "front.normal"}) {
      EXPECT_NEAR(rc.trajectory.at(i, column), rb.trajectory.at(i, column), 1e-10)
          << column << " at " << t;
    }
  }
}

// a dynamic drive adds its inertia I, damping c and stiffness k to the cart's own mass M:
// from the profile's rate v0, x = v0 tau (1 - exp(-t / tau)) with tau = (M + I) / c, or
// x = v0 / w sin(w t) with w = sqrt(k / (M + I))
TEST(DrivenCoordinates, ADynamicDriveAddsInertiaDampingAndStiffness) {
  const double M = 4.0, I = 1.0, v0 = 1.0;
  for (const bool damped : {true, false}) {
    const double c = 2.0, k = 20.0;
    std::ostringstream drive;
    drive << "{xc: {mode: dynamic, inertia: " << I << (damped ? ", damping: 2" : ", stiffness: 20")
          << ", profile: {type: constant_rate, value: 0, rate: " << v0 << "}}}";
    std::string text = driven_cart(drive.str());
    // the cart alone
    text.erase(text.find("  - name: block"), text.find("contacts:") - text.find("  - name: block"));
    text.erase(text.find("contacts:"), text.find("simulation:") - text.find("contacts:"));
    const ScenarioFile file = parse_scenario(text, "damped.yaml");
    const SimulationResult r = run(file.scenario);
    ASSERT_TRUE(r.completed) << r.error;
    const Trajectory& tr = r.trajectory;
    for (std::size_t i = 0; i < tr.num_rows(); ++i) {
      const double t = tr.at(i, 0);
      const double tau = (M + I) / c, w = std::sqrt(k / (M + I));
      const double expected =
          damped ? v0 * tau * (1 - std::exp(-t / tau)) : v0 / w * std::sin(w * t);
      EXPECT_NEAR(tr.at(i, "xc"), expected, 1e-8) << t;
      EXPECT_NEAR(tr.at(i, "xc.drive"), 0.0, 1e-12) << "no servo";
    }
  }
}

// a loop of joints (each body's parent joined after it) and a wheel without a radius
TEST(SubsystemErrors, ALoopOfJointsAndAWheelWithoutRadius) {
  expect_error(
      "subsystems:\n"
      "  - name: pair\n"
      "    bodies: [{name: a, mass: 1, inertia: 1}, {name: b, mass: 1, inertia: 1}]\n"
      "    joints: [{type: revolute, parent: b, child: a, coordinate: qa},\n"
      "             {type: revolute, parent: a, child: b, coordinate: qb}]\n",
      "parent = 'b': must be the base or a body joined earlier");
  for (const char* radius : {"0", "-0.1"}) {
    expect_error(std::string("subsystems:\n"
                             "  - name: disc\n"
                             "    bodies: [{name: disc, mass: 1, inertia: 1}]\n"
                             "    joints: [{type: floating, child: disc, coordinates: [x, y, a]}]\n"
                             "    points: [{name: hub, body: disc, at: [0, 0]}]\n"
                             "contacts: [{name: hub, point: hub, at: [0, 0], wheel: {radius: ") +
                     radius + "}}]\n",
                 "wheel.radius = " + std::string(radius) + ": a wheel's radius must be > 0");
  }
}

TEST(DrivenCoordinates, BadDrivesNameTheFieldAndTheRule) {
  expect_error(driven_cart("{xc: {mode: free, profile: {type: constant, value: 1}}}"),
               "profile = given: a free coordinate has no drive");
  expect_error(driven_cart("{xk: {mode: prescribed}}"),
               "xk = given: a joint drives its own coordinates: xc");
  expect_error(driven_cart("{xc: {mode: prescribed, damping: 1}}"),
               "damping = given: only a dynamic coordinate takes this");
  expect_error(driven_cart("{xc: {mode: dynamic, inertia: -1}}"), "inertia = -1");
  expect_error(driven_cart("{xc: {mode: glide}}"), "glide");
  std::string start = driven_cart(accelerating(1.0));
  start.replace(start.find("{xk: 0"), 6, "{xc: 1, xk: 0");
  expect_error(start, "xc = given: a driven coordinate starts on its profile");
  // a massless cart must be prescribed: free, it has no dynamics
  expect_error(driven_cart("{xc: {mode: free}}", 0.0), "moves but has no mass or inertia");
}

}  // namespace
}  // namespace sepdyn
