// Separation scenarios from examples/separation, each against a prediction made by hand: free
// fall and the plastic impact (drop), the friction-limited acceleration (slip), the quasi-static
// lift-off spin rate (spin-up), ballistic flight off a heaving platform (hop); and events that do
// not depend on the step size.

#include <cmath>
#include <numbers>

#include "support/recorded_gaps.hpp"
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/impact.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

struct ScenarioRun {
  ScenarioFile file;
  SimulationResult result;
};

ScenarioRun run_example(const std::string& name, const std::vector<std::string>& overrides = {}) {
  ScenarioRun r{
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/" + name + ".yaml",
                    overrides),
      {}};
  r.result = run(r.file.scenario);
  EXPECT_TRUE(r.result.completed) << r.result.error;
  return r;
}

std::vector<ContactEvent> events_of(const ScenarioRun& r, EventKind kind) {
  std::vector<ContactEvent> out;
  for (const auto& e : r.result.events) {
    if (e.kind == kind) out.push_back(e);
  }
  return out;
}

constexpr double kMass = 74.0, kG = 10.0;

TEST(Drop, LandsAtTheFreeFallTimeAndLosesThePlasticImpactEnergy) {
  const double h = 0.05;
  const ScenarioRun r = run_example("drop");
  const auto touchdowns = events_of(r, EventKind::Touchdown);
  ASSERT_EQ(touchdowns.size(), 2u);  // both feet, together
  for (const auto& e : touchdowns) {
    EXPECT_NEAR(e.time, std::sqrt(2 * h / kG), 1e-6);
    EXPECT_EQ(e.to, ContactMode::Stuck);
    EXPECT_GT(e.impulse[1], 0.0);  // compressive
    EXPECT_LE(std::abs(e.impulse[0]),
              2.0 * e.impulse[1]);  // inside the friction cone (mu = 1... 2)
  }
  // the impact stops a rigid translation: the loss is the whole 1/2 M v^2 = M g h
  EXPECT_NEAR(touchdowns[0].energy_lost, kMass * kG * h, 1e-5 * kMass * kG * h);
  // and the normal impulses share the momentum M v
  EXPECT_NEAR(touchdowns[0].impulse[1] + touchdowns[1].impulse[1], kMass * std::sqrt(2 * kG * h),
              1e-5);
  // after it the feet rest on the platform: no penetration, no drift, the body at rest
  const Trajectory& tr = r.result.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    ASSERT_GT(tr.at(i, "foot2.gap"), -1e-9) << tr.at(i, "time");
    ASSERT_GT(tr.at(i, "foot3.gap"), -1e-9) << tr.at(i, "time");
  }
  const std::size_t last = tr.num_rows() - 1;
  EXPECT_NEAR(tr.at(last, "yd"), 0.0, 1e-9);
  EXPECT_NEAR(tr.at(last, "foot2.normal") + tr.at(last, "foot3.normal"), kMass * kG, 1e-6);
}

TEST(Drop, PostImpactVelocitiesSatisfyTheConstraints) {
  // Kelvin: a plastic impact loses 1/2 (v- - v+)' M (v- - v+), and leaves J v+ = 0
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/drop.yaml");
  const System& system = *f.scenario.system;
  Eigen::VectorXd q = f.scenario.q0, qd = f.scenario.qd0;
  q[1] -= 0.05;  // at the platform
  qd[1] = -1.0;  // arriving at 1 m/s
  qd[2] = 0.3;   // and turning, so that the impact is not a plain stop
  Workspace ws = system.make_workspace();
  Eigen::VectorXd x = system.make_state(q, qd);
  const Eigen::VectorXd before = x;
  const int n = static_cast<int>(system.dynamic_coordinates().size());
  ws.modes = ModeSet{ContactMode::Separated, ContactMode::Separated};
  Eigen::VectorXd xdot(x.size());
  ASSERT_TRUE(system.derivative(0.0, x.data(), xdot.data(), ws));
  assemble_constrained_system(system.contacts(), ws.modes, ws.data, ws.tau, ws.qdd_prescribed,
                              system.options().baumgarte, ws.constrained);
  const SimultaneousImpact impact = solve_simultaneous_impact(
      system.contacts(), {ImpactRole::Landing, ImpactRole::Landing}, ws.modes, ws.constrained,
      ws.data.mass_matrix, ws.data.qd, system.tolerances());
  ASSERT_TRUE(impact.found);
  EXPECT_EQ(impact.modes.mode[0], ContactMode::Stuck);
  EXPECT_EQ(impact.modes.mode[1], ContactMode::Stuck);
  x.segment(n, n) += impact.velocity_change;
  Data data(system.model());
  auto energy = [&](const Eigen::VectorXd& state) {
    forward_kinematics(system.model(), data, state.head(n), state.segment(n, n));
    return kinetic_energy(system.model(), data);
  };
  forward_kinematics(system.model(), data, x.head(n), x.segment(n, n));
  const Eigen::MatrixXd M = mass_matrix(system.model(), data);
  const Eigen::VectorXd dv = before.segment(n, n) - x.segment(n, n);
  EXPECT_NEAR(energy(before) - energy(x), 0.5 * dv.dot(M * dv), 1e-9);
  EXPECT_NEAR(impact.dissipated, 0.5 * dv.dot(M * dv), 1e-9);
  ContactKinematics k;
  for (const Contact& c : system.contacts()) {
    contact_kinematics(system.model(), data, c, k);
    EXPECT_NEAR(k.gap_rate.norm(), 0.0, 1e-12);
  }
  EXPECT_GT(energy(before) - energy(x), 1.0);
}

TEST(Slip, StartsAtTheAccelerationFrictionAllowsAndSlidesAsCoulombPredicts) {
  const double k = 0.5, mu_s = 0.3, mu_k = 0.2;
  const ScenarioRun r = run_example("slip");
  const auto slips = events_of(r, EventKind::SlipOnset);
  ASSERT_EQ(slips.size(), 1u);
  EXPECT_NEAR(slips[0].time, mu_s * kG / k, 1e-6);  // a = k t = mu_s g
  EXPECT_EQ(slips[0].to, ContactMode::Sliding);
  const Trajectory& tr = r.result.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time"), ts = mu_s * kG / k;
    // relative to the platform: at rest, then v = mu_k g (t - ts) - k (t^2 - ts^2) / 2
    const double v = t < ts ? 0.0 : mu_k * kG * (t - ts) - k * (t * t - ts * ts) / 2;
    ASSERT_NEAR(tr.at(i, "xd"), v, 1e-7) << "t = " << t;
  }
}

// the board ends 1 m behind the puck: it slides off there and falls past the end
TEST(SlideOff, LeavesAtTheBoardsEndAndFallsFreelyPastIt) {
  const double k = 0.5, mu_k = 0.2, ts = 6.0, end = -1.0;
  const ScenarioRun r = run_example("slide-off");
  ASSERT_EQ(r.result.events.size(), 2u);
  const ContactEvent& off = r.result.events[1];
  EXPECT_EQ(off.kind, EventKind::OffEdge);
  EXPECT_EQ(off.to, ContactMode::Separated);
  // lag behind the board d(u) = mu_k g u^2 / 2 - k (u^3 / 6 + ts u^2 / 2), u = t - ts
  auto lag = [&](double u) { return mu_k * kG * u * u / 2 - k * (u * u * u / 6 + ts * u * u / 2); };
  auto rate = [&](double u) { return mu_k * kG * u - k * (u * u / 2 + ts * u); };
  double u = 1.0;
  for (int i = 0; i < 30; ++i) u -= (lag(u) - end) / rate(u);
  EXPECT_NEAR(off.time, ts + u, 1e-6);
  const Trajectory& tr = r.result.trajectory;
  for (std::size_t i = 0; i < tr.num_rows(); ++i) {
    const double t = tr.at(i, "time");
    if (t <= off.time) {
      ASSERT_NEAR(tr.at(i, "y"), 0.0, 1e-9) << "t = " << t;
      continue;
    }
    // free: it falls, and keeps the velocity it left with along the board's motion
    const double dt = t - off.time;
    ASSERT_NEAR(tr.at(i, "y"), -kG * dt * dt / 2, 1e-6) << "t = " << t;
    ASSERT_EQ(tr.at(i, "bottom.mode"), 2.0) << "t = " << t;  // separated
    const double board_speed = k * t * t / 2, left_with = k * off.time * off.time / 2 + rate(u);
    ASSERT_NEAR(tr.at(i, "xd"), left_with - board_speed, 1e-6) << "t = " << t;
  }
}

TEST(SlideOff, AnExtentThatDoesNotHoldTheContactPointIsRefused) {
  for (const std::string bad : {"[0.5, 1]", "[1, -1]", "[-1, -0.5]"}) {
    try {
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/slide-off.yaml",
                    {"contacts[0].extent=" + bad});
      ADD_FAILURE() << bad << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("extent"), std::string::npos) << e.what();
    }
  }
}

TEST(SpinUp, TheInnerFootLiftsOffAtTheQuasiStaticSpinRate) {
  // quasi-static prediction by hand: torso balance 800 th = m1 g k1 sin th + m1 w^2 (r + k1 sin th)
  // k1 cos th; foot 3's normal force from the moments about foot 2:
  // G3 = sum_b (p_b - p_foot2) x f_b / (2 s), f_b = (m_b w^2 (r + x_b), -m_b g); G3(w) = 0
  const double m[3] = {50, 12, 12}, k1 = 0.28, k2 = 0.46, r0 = 3.0,
               s = std::sin(std::numbers::pi / 4);
  auto th1 = [&](double w) {
    double t = 0.0;
    for (int i = 0; i < 60; ++i) {
      const double f = 800 * t - m[0] * kG * k1 * std::sin(t) -
                       m[0] * w * w * (r0 + k1 * std::sin(t)) * k1 * std::cos(t);
      const double df = 800 - m[0] * kG * k1 * std::cos(t) -
                        m[0] * w * w * k1 * (k1 * std::cos(2 * t) - r0 * std::sin(t));
      t -= f / df;
    }
    return t;
  };
  auto G3 = [&](double w) {
    const double t = th1(w), hy = std::cos(std::numbers::pi / 4);
    const double xs[3] = {k1 * std::sin(t), k2 * s, -k2 * s};
    const double ys[3] = {hy + k1 * std::cos(t), hy - k2 * s, hy - k2 * s};
    double moment = 0.0;
    for (int b = 0; b < 3; ++b) {
      const double fx = m[b] * w * w * (r0 + xs[b]), fy = -m[b] * kG;
      moment += (xs[b] - s) * fy - ys[b] * fx;
    }
    return moment / (2 * s);
  };
  ASSERT_NEAR(G3(1.0), 238.98, 0.01);  // case 1's inner foot
  double lo = 0.0, hi = 3.0;
  for (int i = 0; i < 100; ++i) (G3(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double predicted = lo;
  const ScenarioRun r = run_example("spin-up");
  // the first contact to let go is the inner foot. A pinned point foot with no normal force but
  // a shear (the legs' splay) is outside every friction cone, so the foot reaches the cone's
  // edge just before its normal force vanishes (at G3 = |F3| / mu), slides a little and lifts
  // off later: its unloading is the event compared with the quasi-static lift-off
  ASSERT_FALSE(r.result.events.empty());
  const ContactEvent* leaves = &r.result.events.front();
  EXPECT_EQ(leaves->contact, "foot3");
  EXPECT_LT(leaves->force[1], 0.01 * kMass * kG);  // nearly unloaded
  bool lifted = false;
  for (const auto& e : r.result.events)
    lifted = lifted || (e.contact == "foot3" && e.to == ContactMode::Separated);
  EXPECT_TRUE(lifted);
  // the spin rate then: the profile is a smooth ramp of the rate over 30 s
  const double u = leaves->time / 30.0;
  const double rate = 3.0 * u * u * u * (10 - 15 * u + 6 * u * u);
  EXPECT_NEAR(rate, predicted, 0.01 * predicted);
}

TEST(Hop, LeavesWhenThePlatformOutrunsGravityAndLandsBallistically) {
  const double A = 0.05, w = 20.0;
  const ScenarioRun r = run_example("hop");
  const auto lifts = events_of(r, EventKind::LiftOff);
  const auto lands = events_of(r, EventKind::Touchdown);
  ASSERT_GE(lifts.size(), 2u);
  ASSERT_GE(lands.size(), 2u);
  // the feet unload when the platform's downward acceleration reaches g: A w^2 cos(w t) = -g
  const double t_off = std::acos(-kG / (A * w * w)) / w;
  EXPECT_NEAR(lifts[0].time, t_off, 1e-6);
  EXPECT_NEAR(lifts[1].time, t_off, 1e-6);  // both feet together
  // ballistic flight from the platform's height and speed at lift-off until the platform meets
  // the feet again: A (1 - cos w t) = y0 + v0 (t - t_off) - g (t - t_off)^2 / 2
  const double y0 = A * (1 - std::cos(w * t_off)), v0 = A * w * std::sin(w * t_off);
  auto gap = [&](double t) {
    const double d = t - t_off;
    return y0 + v0 * d - 0.5 * kG * d * d - A * (1 - std::cos(w * t));
  };
  double a = t_off + 0.05, b = t_off + 1.0;
  for (int i = 0; i < 200; ++i) (gap(0.5 * (a + b)) > 0 ? a : b) = 0.5 * (a + b);
  EXPECT_NEAR(lands[0].time, a, 1e-6);
  // the impact takes the relative speed: 1/2 M (v_body - v_platform)^2
  const double d = a - t_off, dv = (v0 - kG * d) - A * w * std::sin(w * a);
  EXPECT_NEAR(lands[0].energy_lost, 0.5 * kMass * dv * dv, 1e-3 * 0.5 * kMass * dv * dv);
  EXPECT_EQ(lands[0].to, ContactMode::Stuck);  // and the feet stick again
  EXPECT_EQ(lands[1].to, ContactMode::Stuck);
}

TEST(Events, DoNotDependOnTheMaximumStepOrTheOutputInterval) {
  for (const char* name : {"drop", "hop", "slip", "slide-off"}) {
    const ScenarioRun fine = run_example(name, {"simulation.max_step=1e-3"});
    const ScenarioRun coarse =
        run_example(name, {"simulation.max_step=0.1", "simulation.output_interval=0.05"});
    ASSERT_EQ(fine.result.events.size(), coarse.result.events.size()) << name;
    for (std::size_t i = 0; i < fine.result.events.size(); ++i) {
      EXPECT_NEAR(fine.result.events[i].time, coarse.result.events[i].time, 1e-8)
          << name << " event " << i;
    }
  }
}

// Odeint's Dormand-Prince locates each event on its dense output: the same events as CVODE at
// each example's own tolerances, at the same times, and the drop's touchdown at the free-fall
// time
TEST(Events, OdeintDopri5FindsTheSameEvents) {
  for (const char* name : {"drop", "hop", "slip", "slide-off"}) {
    const ScenarioRun cvode = run_example(name);
    const ScenarioRun odeint = run_example(name, {"simulation.integrator=odeint-dopri5"});
    ASSERT_EQ(odeint.result.events.size(), cvode.result.events.size()) << name;
    for (std::size_t i = 0; i < cvode.result.events.size(); ++i) {
      const ContactEvent &a = odeint.result.events[i], &b = cvode.result.events[i];
      EXPECT_EQ(a.contact, b.contact) << name << " event " << i;
      EXPECT_EQ(a.kind, b.kind) << name << " event " << i;
      EXPECT_NEAR(a.time, b.time, 1e-8) << name << " event " << i;
    }
  }
  const ScenarioRun drop = run_example("drop", {"simulation.integrator=odeint-dopri5"});
  EXPECT_NEAR(drop.result.events.front().time, std::sqrt(2 * 0.05 / kG), 1e-9);
}

TEST(Events, Rk4FindsTheSameEvents) {
  const ScenarioRun cvode = run_example("slip");
  const ScenarioRun rk4 =
      run_example("slip", {"simulation.integrator=rk4", "simulation.step=1e-3"});
  ASSERT_EQ(rk4.result.events.size(), 1u);
  EXPECT_NEAR(rk4.result.events[0].time, cvode.result.events[0].time, 1e-8);
}

}  // namespace
}  // namespace sepdyn

namespace sepdyn {
namespace {

// every point with a platform contact stays above the platform wherever it is over it (beyond
// the edge, as in the spin-up's fall, it may go lower)
TEST(Events, NoScenarioPenetratesThePlatform) {
  for (const char* name : {"drop", "slip", "spin-up", "hop", "slide-off"}) {
    const ScenarioRun r = run_example(name);
    const System& system = *r.file.scenario.system;
    const auto gaps = test::recorded_gaps(system, r.result.trajectory);
    for (std::size_t c = 0; c < system.contacts().size(); ++c) {
      if (system.contacts()[c].surface != 0) continue;
      for (std::size_t row = 0; row < gaps.size(); ++row) {
        if (!gaps[row][c].over_surface) continue;
        ASSERT_GT(gaps[row][c].normal, -1e-9) << name << " " << system.contacts()[c].spec.name
                                              << " at t = " << r.result.trajectory.at(row, 0);
      }
    }
  }
}

}  // namespace
}  // namespace sepdyn
