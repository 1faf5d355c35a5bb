// The domain of attraction: the Lyapunov equation against its closed form, the Lyapunov estimate
// against the simulated basin (every start inside the estimate recovers), basin axes and the
// perturbed starts they define.

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "sepdyn/analysis/basin.hpp"
#include "sepdyn/analysis/lyapunov.hpp"
#include "sepdyn/analysis/stability.hpp"
#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/contact.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/io/scenario_file.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {
namespace {

ScenarioFile example(int n, const std::vector<std::string>& sets = {}) {
  return load_scenario(
      std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case" + std::to_string(n) + ".yaml", sets);
}

TEST(Lyapunov, DampedOscillatorHasItsClosedForm) {
  // A = [0 1; -a -b]: p12 = 1/(2a), p22 = (p12 + 1/2)/b, p11 = a p22 + b p12
  const double a = 7.0, b = 0.6;
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -a, -b;
  const Eigen::MatrixXd P = solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2));
  const double p12 = 1 / (2 * a), p22 = (p12 + 0.5) / b, p11 = a * p22 + b * p12;
  EXPECT_NEAR(P(0, 1), p12, 1e-12);
  EXPECT_NEAR(P(1, 0), p12, 1e-12);
  EXPECT_NEAR(P(1, 1), p22, 1e-12);
  EXPECT_NEAR(P(0, 0), p11, 1e-12);
}

TEST(Lyapunov, SolvesLargerSystemsAndRefusesAnIllPosedOne) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  Eigen::MatrixXd A(6, 6), W(6, 6);
  for (Eigen::Index i = 0; i < 36; ++i) A.data()[i] = n01(rng), W.data()[i] = n01(rng);
  A -= (Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff() + 0.5) *
       Eigen::MatrixXd::Identity(6, 6);  // Hurwitz
  const Eigen::MatrixXd Q = W * W.transpose();
  const Eigen::MatrixXd P = solve_lyapunov(A, Q);
  EXPECT_LT((A.transpose() * P + P * A + Q).norm(), 1e-10 * Q.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
  const Eigen::MatrixXd saddle = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  EXPECT_THROW(solve_lyapunov(saddle, Eigen::MatrixXd::Identity(2, 2)), InputError);
}

struct Analysed {
  ScenarioFile file;
  Equilibrium eq;
  Linearization lin;
  Stability st;
  MinimalChart chart;
  explicit Analysed(ScenarioFile f)
      : file(std::move(f)),
        eq(find_equilibrium(file.scenario, 0.0)),
        lin(linearize(file.scenario, eq, 0.0)),
        st(assess(lin.eigenvalues)),
        chart(file.scenario, eq.q, 0.0) {}
};

// a start recovers: it keeps every contact and returns to the equilibrium
bool recovers(const Analysed& a, const Eigen::VectorXd& z0, std::string& why) {
  Eigen::VectorXd q, qd;
  if (!a.chart.state(z0, q, qd)) {
    why = "no state";
    return false;
  }
  SimulationOptions o = a.file.scenario.simulation;
  o.end_time = 3 * a.st.settling_time;
  o.output_interval = o.end_time;
  o.stop_at_first_event = true;
  const SimulationResult r =
      simulate(*a.file.scenario.system, a.file.scenario.system->make_state(q, qd), o);
  if (!r.completed || !r.events.empty()) {
    why = r.completed ? std::string("a ") + to_string(r.events.front().kind) : r.error;
    return false;
  }
  const Trajectory& t = r.trajectory;
  const int n = static_cast<int>(q.size());
  Eigen::VectorXd qe(n), qde(n);
  for (int i = 0; i < n; ++i) {
    qe[i] = t.at(t.num_rows() - 1, 1 + static_cast<std::size_t>(i));
    qde[i] = t.at(t.num_rows() - 1, 1 + static_cast<std::size_t>(n + i));
  }
  const double end = a.chart.coordinates(qe, qde).norm();
  why = "ended at |z| = " + std::to_string(end);
  return end < 0.02 * z0.norm();
}

// the estimate's promise, checked by simulation: random starts inside it (and on its boundary)
// all keep their contacts and return; and the estimate is not vacuous
TEST(DomainOfAttraction, EveryStartInsideTheLyapunovEstimateRecovers) {
  for (int c : {1, 3}) {
    const Analysed a(example(c));
    ASSERT_TRUE(a.st.stable);
    const LyapunovEstimate e = estimate_domain_of_attraction(a.chart, a.lin.A);
    ASSERT_GT(e.level, 0.0);
    ASSERT_TRUE(std::isfinite(e.level));
    const Eigen::Index n = 2 * a.chart.size();
    // the bound is real: at its limiting point V cannot decrease or the mode fails
    Workspace ws = a.file.scenario.system->make_workspace();
    EXPECT_FALSE(lyapunov_violation(a.chart, e.P, e.limiting_point, ws).empty()) << e.limited_by;
    EXPECT_NEAR(e.limiting_point.dot(e.P * e.limiting_point), e.level, 1e-3 * e.level);
    std::mt19937 rng(11);
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const Eigen::LLT<Eigen::MatrixXd> llt(e.P);
    for (int s = 0; s < 24; ++s) {
      Eigen::VectorXd w(n);
      for (Eigen::Index i = 0; i < n; ++i) w[i] = n01(rng);
      const double fraction = s < 8 ? 0.999 : u01(rng);  // a third on the boundary itself
      w *= std::sqrt(fraction * e.level) / w.norm();
      const Eigen::VectorXd z0 = llt.matrixU().solve(w);
      EXPECT_NEAR(z0.dot(e.P * z0), fraction * e.level, 1e-9 * e.level);
      EXPECT_TRUE(lyapunov_violation(a.chart, e.P, z0, ws).empty());
      std::string why;
      EXPECT_TRUE(recovers(a, z0, why)) << "case " << c << " sample " << s << ": " << why;
    }
  }
}

TEST(DomainOfAttraction, TheBasinMapRecoversInsideTheEstimateAndFallsFarOutside) {
  const Analysed a(example(1));
  const LyapunovEstimate e = estimate_domain_of_attraction(a.chart, a.lin.A);
  const System& system = *a.file.scenario.system;
  const BasinAxis x = parse_basin_axis(system, "x", "q.th1=-0.9:0.9:13");
  const BasinAxis y = parse_basin_axis(system, "y", "qd.th1=-9:9:13");
  const BasinMap map = basin_map(a.file.scenario, a.chart, x, y, &e, a.st.settling_time);
  ASSERT_EQ(map.cells.size(), 169u);
  int inside = 0, recovered = 0, fell = 0, at_start = 0;
  for (const auto& c : map.cells) {
    ASSERT_TRUE(std::isfinite(c.level));
    if (c.level <= e.level) {
      ++inside;
      EXPECT_EQ(c.outcome, BasinOutcome::Recovered) << c.x << ", " << c.y;
    }
    recovered += c.outcome == BasinOutcome::Recovered;
    fell += c.outcome == BasinOutcome::LostContact || c.outcome == BasinOutcome::Slipped;
    at_start += c.outcome == BasinOutcome::LiftsAtStart || c.outcome == BasinOutcome::SlipsAtStart;
  }

  EXPECT_GE(inside, 1);          // the equilibrium itself at least
  EXPECT_GT(recovered, inside);  // the estimate is conservative
  // and the map reaches the fall: case 1's feet need a friction of 0.91 at rest (mu = 1), so
  // most offsets start with a foot outside its cone or pulling, whose modes change at once
  EXPECT_GT(fell + at_start, 20);
  EXPECT_GT(at_start, 0);
  // the Lyapunov boundary on the map's plane: every point at level c
  const auto trace = level_set_trace(a.chart, e, x, y, 36);
  ASSERT_EQ(trace.size(), 37u);
  for (const auto& p : trace) {
    Eigen::VectorXd q, qd;
    ASSERT_TRUE(perturbed_state(a.chart, x, y, p[0], p[1], q, qd));
    const Eigen::VectorXd z = a.chart.coordinates(q, qd);
    EXPECT_NEAR(z.dot(e.P * z), e.level, 1e-6 * e.level);
  }
}

TEST(DomainOfAttraction, AnUnstableEquilibriumHasNoEstimateAndItsStartsFall) {
  const Analysed a(example(3, {"controller[1].kp=0", "controller[1].kd=0"}));
  ASSERT_FALSE(a.st.stable);
  EXPECT_THROW(estimate_domain_of_attraction(a.chart, a.lin.A), InputError);
  const System& system = *a.file.scenario.system;
  BasinOptions o;
  o.horizon = 4.0;
  const BasinMap map =
      basin_map(a.file.scenario, a.chart, parse_basin_axis(system, "x", "q.th3=-0.05:0.05:3"),
                parse_basin_axis(system, "y", "qd.th3=-0.1:0.1:2"), nullptr, a.st.settling_time, o);
  for (const auto& c : map.cells)
    EXPECT_NE(c.outcome, BasinOutcome::Recovered) << c.x << ", " << c.y;
}

TEST(BasinAxis, PerturbedStartsOffsetTheAxisCoordinateAndKeepTheContacts) {
  const Analysed a(example(3));
  const System& system = *a.file.scenario.system;
  const BasinAxis x = parse_basin_axis(system, "x", "q.th3=-0.2:0.2:5");
  const BasinAxis y = parse_basin_axis(system, "y", "qd.th1=-1:1:5");
  EXPECT_EQ(x.unit, "rad");
  EXPECT_EQ(y.unit, "rad/s");
  EXPECT_DOUBLE_EQ(x.value(4), 0.2);
  Eigen::VectorXd q, qd;
  ASSERT_TRUE(perturbed_state(a.chart, x, y, 0.15, -0.7, q, qd));
  const int th3 = system.model().coordinate_index("th3"),
            th1 = system.model().coordinate_index("th1");
  EXPECT_NEAR(q[th3] - a.eq.q[th3], 0.15, 1e-12);
  EXPECT_NEAR(qd[th1], -0.7, 1e-12);
  const ConstraintResidual r = constraint_residual(system, q, qd);
  EXPECT_LT(r.position, 1e-11) << r.detail;
  EXPECT_LT(r.velocity, 1e-9) << r.detail;
}

// the velocity of a model point in the base frame, from forward kinematics already in `data`
Vector2 point_velocity_in_base(const System& system, const Data& data, const std::string& point) {
  ContactSpec probe;
  probe.name = "probe";
  probe.point = point;
  const Contact c = compile_contacts(system.model(), {probe}).front();
  ContactKinematics k;
  contact_kinematics(system.model(), data, c, k);
  return k.gap_rate;
}

// a push on a free body changes its linear momentum by the impulse; on the standing biped the
// feet hold, and the work done, 1/2 p v (from rest), is the kinetic energy it gets
TEST(BasinAxis, APushChangesTheMomentumByTheImpulse) {
  const ScenarioFile drop =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/drop.yaml");
  const System& free = *drop.scenario.system;
  const MinimalChart chart(drop.scenario, drop.scenario.q0, 0.0);
  ASSERT_EQ(chart.size(), free.model().num_coordinates());  // in the air: no constraint
  const BasinAxis px = parse_basin_axis(free, "x", "push.head.x=-10:10:3");
  const BasinAxis py = parse_basin_axis(free, "y", "push.hip.y=-10:10:3");
  EXPECT_EQ(px.unit, "N s");
  Eigen::VectorXd q, qd;
  ASSERT_TRUE(perturbed_state(chart, px, py, 6.0, -4.0, q, qd));
  Data data(free.model());
  forward_kinematics(free.model(), data, q, qd);
  const Vector2 momentum = free.model().body_mass() * centre_of_mass_velocity(free.model(), data);
  EXPECT_NEAR(momentum.x(), 6.0, 1e-9);
  EXPECT_NEAR(momentum.y(), -4.0, 1e-9);

  const Analysed a(example(1));
  const System& standing = *a.file.scenario.system;
  const BasinAxis head = parse_basin_axis(standing, "x", "push.head.x=-30:30:5");
  const BasinAxis none = parse_basin_axis(standing, "y", "qd.th1=0:1:2");
  ASSERT_TRUE(perturbed_state(a.chart, head, none, 20.0, 0.0, q, qd));
  const ConstraintResidual r = constraint_residual(standing, q, qd);
  EXPECT_LT(r.velocity, 1e-9) << r.detail;  // the feet hold
  // and on a push at the hip, which the two pinned legs hold still, nothing moves
  Eigen::VectorXd qh, qdh;
  ASSERT_TRUE(perturbed_state(a.chart, parse_basin_axis(standing, "x", "push.hip.x=-1:1:3"), none,
                              20.0, 0.0, qh, qdh));
  Data d(standing.model());
  Eigen::VectorXd q0 = q, qd0 = qd;
  ASSERT_TRUE(perturbed_state(a.chart, head, none, 0.0, 0.0, q0, qd0));
  const Eigen::VectorXd dv = qd - qd0;
  EXPECT_LT((qdh - qd0).norm(), 1e-9);
  EXPECT_GT(dv.norm(), 0.1);
  forward_kinematics(standing.model(), d, q, dv);  // the velocity change alone
  const double energy = kinetic_energy(standing.model(), d);
  const Vector2 head_velocity = point_velocity_in_base(standing, d, "head");
  EXPECT_NEAR(energy, 0.5 * 20.0 * head_velocity.x(), 1e-9 * energy);
}

TEST(BasinAxis, BadSpecificationsNameTheFieldAndWhatIsExpected) {
  const ScenarioFile f = example(1);
  const System& system = *f.scenario.system;
  for (const std::string spec :
       {"th1=-1:1:5", "p.th1=-1:1:5", "q.th9=-1:1:5", "q.th1=-1:1", "q.th1=1:-1:5", "q.th1=-1:1:1",
        "q.th1=-1:x:5", "q.beta=0:1:3", "push.knee.x=0:1:3", "push.hip.z=0:1:3"}) {
    try {
      parse_basin_axis(system, "--basin-x", spec);
      ADD_FAILURE() << spec << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--basin-x"), std::string::npos) << e.what();
    }
  }
}

TEST(Simulation, StopsAtTheFirstEventWithItsTrigger) {
  const ScenarioFile f =
      load_scenario(std::string(SEPDYN_SOURCE_DIR) + "/examples/separation/drop.yaml");
  SimulationOptions o = f.scenario.simulation;
  o.stop_at_first_event = true;
  const SimulationResult r = simulate(*f.scenario.system, f.scenario.initial_state(), o);
  ASSERT_TRUE(r.completed) << r.error;
  ASSERT_TRUE(r.stopped_at_event);
  ASSERT_GE(r.events.size(), 1u);
  EXPECT_EQ(r.events.front().kind, EventKind::Touchdown);
  EXPECT_DOUBLE_EQ(r.trajectory.at(r.trajectory.num_rows() - 1, "time"), r.events.front().time);
  EXPECT_LT(r.events.front().time, o.end_time);
}

}  // namespace
}  // namespace sepdyn
