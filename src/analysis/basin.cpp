#include "sepdyn/analysis/basin.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <Eigen/Dense>

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/contact.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/dynamics/kinematics.hpp"
#include "sepdyn/sim/initial_state.hpp"

namespace sepdyn {
namespace {

// minimum-norm correction over the dynamic coordinates other than `fixed`
Eigen::VectorXd free_step(const System& system,
                          const Eigen::MatrixXd& J,
                          const Eigen::VectorXd& residual,
                          const std::vector<int>& fixed) {
  const auto& dyn = system.dynamic_coordinates();
  std::vector<int> free;
  for (int c : dyn) {
    if (std::find(fixed.begin(), fixed.end(), c) == fixed.end()) free.push_back(c);
  }
  Eigen::MatrixXd Jf(J.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t i = 0; i < free.size(); ++i)
    Jf.col(static_cast<Eigen::Index>(i)) = J.col(free[i]);
  const Eigen::VectorXd s = Jf.completeOrthogonalDecomposition().solve(-residual);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(J.cols());
  for (std::size_t i = 0; i < free.size(); ++i) step[free[i]] = s[static_cast<Eigen::Index>(i)];
  return step;
}

// the velocity change of an impulse p at a point along a base-frame axis, with the active
// contacts holding: M dv = Jp' p + Jc' L, Jc dv = 0 (over the dynamic coordinates)
Eigen::VectorXd push_response(const System& system,
                              const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd,
                              const BasinAxis& axis,
                              double impulse,
                              const Eigen::MatrixXd& contact_rows) {
  const Model& model = system.model();
  ContactSpec probe;
  probe.name = "push";
  probe.point = axis.point;
  const Contact pushed = compile_contacts(model, {probe}).front();
  Data data(model);
  forward_kinematics(model, data, q, qd);
  ContactKinematics k;
  contact_kinematics(model, data, pushed, k);  // rows: the point along the base frame's x, y
  const auto& dyn = system.dynamic_coordinates();
  const auto nd = static_cast<Eigen::Index>(dyn.size());
  const MatrixN& M = mass_matrix(model, data);
  Eigen::MatrixXd Md(nd, nd), Jc(contact_rows.rows(), nd);
  Eigen::VectorXd f(nd);
  for (Eigen::Index i = 0; i < nd; ++i) {
    f[i] = impulse * k.jacobian(axis.direction, dyn[static_cast<std::size_t>(i)]);
    Jc.col(i) = contact_rows.col(dyn[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < nd; ++j)
      Md(i, j) = M(dyn[static_cast<std::size_t>(i)], dyn[static_cast<std::size_t>(j)]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(Md);
  Eigen::VectorXd dv = llt.solve(f);
  if (Jc.rows() > 0) {
    const Eigen::MatrixXd MinvJt = llt.solve(Jc.transpose());
    dv -= MinvJt * (Jc * MinvJt).completeOrthogonalDecomposition().solve(Jc * dv);
  }
  Eigen::VectorXd out = Eigen::VectorXd::Zero(q.size());
  for (Eigen::Index i = 0; i < nd; ++i) out[dyn[static_cast<std::size_t>(i)]] = dv[i];
  return out;
}

double parse_number(const std::string& field, const std::string& text) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  check_input(used == text.size() && used > 0 && std::isfinite(v), field, "'" + text + "'",
              "a finite number");
  return v;
}

}  // namespace

const char* to_string(BasinOutcome outcome) {
  switch (outcome) {
    case BasinOutcome::Recovered:
      return "recovered";
    case BasinOutcome::LostContact:
      return "lost contact";
    case BasinOutcome::Slipped:
      return "slipped";
    case BasinOutcome::LiftsAtStart:
      return "lifts at start";
    case BasinOutcome::SlipsAtStart:
      return "slips at start";
    case BasinOutcome::NotSettled:
      return "not settled";
    case BasinOutcome::Failed:
      return "failed";
    case BasinOutcome::Infeasible:
      return "infeasible";
  }
  return "?";
}

BasinAxis parse_basin_axis(const System& system,
                           const std::string& field,
                           const std::string& spec) {
  const std::string expected =
      "q.NAME=MIN:MAX:COUNT, qd.NAME=MIN:MAX:COUNT or push.POINT.x=MIN:MAX:COUNT (or .y)";
  const auto eq = spec.find('=');
  const auto dot = spec.find('.');
  check_input(eq != std::string::npos && dot != std::string::npos && dot < eq, field,
              "'" + spec + "'", expected);
  BasinAxis axis;
  const std::string kind = spec.substr(0, dot), name = spec.substr(dot + 1, eq - dot - 1);
  const Model& model = system.model();
  axis.label = spec.substr(0, eq);
  if (kind == "push") {
    const auto last = name.rfind('.');
    check_input(
        last != std::string::npos && (name.substr(last + 1) == "x" || name.substr(last + 1) == "y"),
        field, "'" + spec + "'", "push.POINT.x or push.POINT.y (the base frame's axes)");
    axis.kind = BasinAxis::Kind::Push;
    axis.point = name.substr(0, last);
    axis.direction = name.substr(last + 1) == "x" ? 0 : 1;
    bool known = false;
    for (const auto& p : model.points()) known = known || p.name == axis.point;
    check_input(known, field, axis.point, "a point of the model");
    axis.unit = "N s";
  } else {
    check_input(kind == "q" || kind == "qd", field, "'" + spec + "'",
                expected + " (q: a coordinate's offset, qd: its rate, push: an impulse)");
    axis.kind = kind == "q" ? BasinAxis::Kind::Coordinate : BasinAxis::Kind::Rate;
    axis.coordinate = model.coordinate_index(name, field);
    const auto& dyn = system.dynamic_coordinates();
    check_input(std::find(dyn.begin(), dyn.end(), axis.coordinate) != dyn.end(), field, name,
                "a dynamic coordinate (this one is prescribed by its profile)");
    const bool angle = model.coordinates()[axis.coordinate].is_angle;
    axis.unit = std::string(angle ? "rad" : "m") + (kind == "qd" ? "/s" : "");
  }
  const std::string range = spec.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = range.find(':', c1 == std::string::npos ? 0 : c1 + 1);
  check_input(c1 != std::string::npos && c2 != std::string::npos, field, "'" + spec + "'",
              expected);
  axis.min = parse_number(field, range.substr(0, c1));
  axis.max = parse_number(field, range.substr(c1 + 1, c2 - c1 - 1));
  const double count = parse_number(field, range.substr(c2 + 1));
  check_input(axis.max > axis.min, field, axis.max, "MAX > MIN");
  check_input(count >= 2 && count <= 1000 && count == std::floor(count), field, count,
              "COUNT an integer in [2, 1000]");
  axis.count = static_cast<int>(count);
  return axis;
}

std::array<BasinAxis, 2> default_basin_axes(const MinimalChart& chart,
                                            const LyapunovEstimate* lyapunov) {
  const System& system = chart.system();
  const auto& dyn = system.dynamic_coordinates();
  const Eigen::MatrixXd& N = chart.tangent();
  Eigen::Index best = 0;
  for (Eigen::Index i = 0; i < N.rows(); ++i) {
    if (N.row(i).norm() >= N.row(best).norm() - 1e-12) best = i;
  }
  std::array<BasinAxis, 2> axes;
  const Model& model = system.model();
  const int c = dyn[static_cast<std::size_t>(best)];
  const bool angle = model.coordinates()[c].is_angle;
  const Eigen::Index k = chart.size();
  for (int a = 0; a < 2; ++a) {
    BasinAxis& axis = axes[static_cast<std::size_t>(a)];
    axis.kind = a == 0 ? BasinAxis::Kind::Coordinate : BasinAxis::Kind::Rate;
    axis.coordinate = c;
    axis.label = std::string(a == 0 ? "q." : "qd.") + model.coordinates()[c].name;
    axis.unit = std::string(angle ? "rad" : "m") + (a == 1 ? "/s" : "");
    axis.count = 21;
    double reach = a == 0 ? 0.2 : 1.0;
    if (lyapunov && lyapunov->level > 0.0 && k > 0) {
      // one unit of the coordinate (rate) is z = N' e / |N' e|^2 to first order
      Eigen::VectorXd d = Eigen::VectorXd::Zero(2 * k);
      const Eigen::VectorXd row = N.row(best).transpose();
      (a == 0 ? d.head(k) : d.tail(k)) = row / row.squaredNorm();
      reach = 8.0 * std::sqrt(lyapunov->level / d.dot(lyapunov->P * d));
    }
    axis.min = -reach;
    axis.max = reach;
  }
  return axes;
}

bool perturbed_state(const MinimalChart& chart,
                     const BasinAxis& x,
                     const BasinAxis& y,
                     double a,
                     double b,
                     Eigen::VectorXd& q,
                     Eigen::VectorXd& qd) {
  const System& system = chart.system();
  q = chart.origin();
  qd = Eigen::VectorXd::Zero(q.size());
  apply_prescribed_profiles(system.model(), chart.time(), q, qd);
  std::vector<int> fixed_q, fixed_qd;
  for (const auto& [axis, v] : {std::pair{&x, a}, std::pair{&y, b}}) {
    if (axis->kind == BasinAxis::Kind::Coordinate) {
      q[axis->coordinate] += v;
      fixed_q.push_back(axis->coordinate);
    } else if (axis->kind == BasinAxis::Kind::Rate) {
      qd[axis->coordinate] += v;
      fixed_qd.push_back(axis->coordinate);
    }
  }
  Eigen::VectorXd gap, rate;
  Eigen::MatrixXd J;
  bool converged = false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    active_constraint_rows(system, q, qd, gap, rate, J);
    if (!gap.allFinite()) return false;
    if (gap.size() == 0 || gap.cwiseAbs().maxCoeff() < 1e-12) {
      converged = true;
      break;
    }
    q += free_step(system, J, gap, fixed_q);
  }
  if (!converged) return false;
  active_constraint_rows(system, q, qd, gap, rate, J);
  if (rate.size() > 0) {
    qd += free_step(system, J, rate, fixed_qd);
    active_constraint_rows(system, q, qd, gap, rate, J);
    if (!(rate.cwiseAbs().maxCoeff() < 1e-9)) return false;
  }
  for (const auto& [axis, v] : {std::pair{&x, a}, std::pair{&y, b}}) {
    if (axis->kind == BasinAxis::Kind::Push) qd += push_response(system, q, qd, *axis, v, J);
  }
  return q.allFinite() && qd.allFinite();
}

BasinMap basin_map(const Scenario& scenario,
                   const MinimalChart& chart,
                   const BasinAxis& x,
                   const BasinAxis& y,
                   const LyapunovEstimate* lyapunov,
                   double predicted_settling,
                   const BasinOptions& options,
                   const ProgressFn& progress) {
  check_input(options.horizon >= 0.0 && std::isfinite(options.horizon), "--basin-horizon",
              options.horizon, "a time >= 0 (s; 0: from the predicted settling time)");
  check_input(options.tolerance > 0.0 && options.tolerance < 1.0, "--basin-tolerance",
              options.tolerance, "in (0, 1)");
  const auto start = std::chrono::steady_clock::now();
  const System& system = *scenario.system;
  BasinMap map;
  map.x = x;
  map.y = y;
  map.tolerance = options.tolerance;
  map.horizon = options.horizon > 0.0 ? options.horizon
                : std::isfinite(predicted_settling)
                    ? std::clamp(2.0 * predicted_settling, 1.0, 60.0)
                    : scenario.simulation.end_time - scenario.simulation.start_time;
  SimulationOptions run = scenario.simulation;
  run.start_time = chart.time();
  run.end_time = chart.time() + map.horizon;
  run.output_interval = map.horizon / 100.0;
  run.stop_at_first_event = true;
  const std::size_t total = static_cast<std::size_t>(x.count) * static_cast<std::size_t>(y.count);
  map.cells.resize(total);
  std::vector<std::size_t> normal_columns, shear_columns;
  {
    const Trajectory columns = make_trajectory(system);
    for (const auto& c : system.contacts()) {
      normal_columns.push_back(columns.column(c.spec.name + ".normal"));
      shear_columns.push_back(columns.column(c.spec.name + ".shear"));
    }
  }
  auto classify = [&](std::size_t index) {
    BasinCell& cell = map.cells[index];
    cell.x = x.value(static_cast<int>(index % static_cast<std::size_t>(x.count)));
    cell.y = y.value(static_cast<int>(index / static_cast<std::size_t>(x.count)));
    cell.level = NAN;
    Eigen::VectorXd q, qd;
    if (!perturbed_state(chart, x, y, cell.x, cell.y, q, qd)) {
      cell.outcome = BasinOutcome::Infeasible;
      return;
    }
    const Eigen::VectorXd z0 = chart.coordinates(q, qd);
    if (lyapunov) cell.level = z0.dot(lyapunov->P * z0);
    SimulationResult r;
    try {
      r = simulate(system, system.make_state(q, qd), run);
    } catch (const InputError& e) {  // no contact modes are consistent at the start
      cell.outcome = BasinOutcome::Failed;
      cell.error = e.what();
      return;
    }
    const Trajectory& t = r.trajectory;
    cell.time = map.horizon;
    cell.outcome = BasinOutcome::NotSettled;
    // bilateral contacts never lift off: their fall is a pull, their slip a force outside the cone
    for (std::size_t row = 0; row < t.num_rows(); ++row) {
      for (std::size_t c = 0; c < system.contacts().size(); ++c) {
        const ContactSpec& spec = system.contacts()[c].spec;
        if (spec.unilateral || system.initial_modes().mode[c] == ContactMode::Separated) continue;
        const double fn = t.at(row, normal_columns[c]), ft = t.at(row, shear_columns[c]);
        const bool lost = fn < 0.0,
                   slipped = system.initial_modes().mode[c] == ContactMode::Stuck &&
                             std::abs(ft) > spec.friction_static * fn;
        if (lost || slipped) {
          cell.outcome = lost ? BasinOutcome::LostContact : BasinOutcome::Slipped;
          cell.time = t.at(row, 0) - run.start_time;
          return;
        }
      }
    }
    if (!r.events.empty()) {
      // a start whose own modes cannot hold (a foot that would pull, a shear outside the cone)
      // is no recovery: its modes change at once
      const ContactEvent& first = r.events.front();
      const bool slipped = first.kind == EventKind::SlipOnset;
      if (first.at_start) {
        cell.outcome = slipped ? BasinOutcome::SlipsAtStart : BasinOutcome::LiftsAtStart;
      } else {
        cell.outcome = slipped ? BasinOutcome::Slipped : BasinOutcome::LostContact;
      }
      cell.time = r.events.front().time - run.start_time;
      return;
    }
    if (!r.completed) {
      cell.outcome = BasinOutcome::Failed;
      cell.time = r.failed_at - run.start_time;
      cell.error = r.error;
      return;
    }
    const std::size_t last = t.num_rows() - 1;
    const int n = system.model().num_coordinates();
    Eigen::VectorXd qe(n), qde(n);
    for (int i = 0; i < n; ++i) {
      qe[i] = t.at(last, 1 + static_cast<std::size_t>(i));
      qde[i] = t.at(last, 1 + static_cast<std::size_t>(n + i));
    }
    cell.final_norm = chart.coordinates(qe, qde).norm();
    if (cell.final_norm <= options.tolerance * z0.norm() + 1e-6)
      cell.outcome = BasinOutcome::Recovered;
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers = static_cast<unsigned>(std::min<std::size_t>(
      total, options.threads > 0 ? static_cast<unsigned>(options.threads) : hardware));
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < total;) {
      classify(i);
      const std::size_t d = done.fetch_add(1) + 1;
      if (progress) {
        const std::lock_guard<std::mutex> lock(report);
        progress(static_cast<double>(d), static_cast<double>(total));
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  map.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

std::vector<std::array<double, 2>> level_set_trace(const MinimalChart& chart,
                                                   const LyapunovEstimate& estimate,
                                                   const BasinAxis& x,
                                                   const BasinAxis& y,
                                                   int points) {
  std::vector<std::array<double, 2>> trace;
  if (!(estimate.level > 0.0)) return trace;
  // scale the directions by the axes' spans so the trace is sampled evenly on the map
  const double sx = 0.5 * (x.max - x.min), sy = 0.5 * (y.max - y.min);
  auto level = [&](double a, double b) {
    Eigen::VectorXd q, qd;
    if (!perturbed_state(chart, x, y, a, b, q, qd)) return double(INFINITY);
    const Eigen::VectorXd z = chart.coordinates(q, qd);
    return z.dot(estimate.P * z);
  };
  for (int p = 0; p <= points; ++p) {
    const double angle = 2.0 * M_PI * p / points;
    const double dx = sx * std::cos(angle), dy = sy * std::sin(angle);
    double inside = 0.0, outside = 1e-3;
    while (level(outside * dx, outside * dy) < estimate.level && outside < 1e3) outside *= 2.0;
    if (outside >= 1e3) continue;
    for (int b = 0; b < 50; ++b) {
      const double mid = 0.5 * (inside + outside);
      (level(mid * dx, mid * dy) < estimate.level ? inside : outside) = mid;
    }
    trace.push_back({inside * dx, inside * dy});
  }
  return trace;
}

}  // namespace sepdyn
