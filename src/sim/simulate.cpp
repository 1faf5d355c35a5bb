// The simulation loop (Simulator::run, simulate): the integrator between output times, the
// contact events and their mode switches, the delays' breakpoints, the samples, the stop
// conditions.
#include "sepdyn/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sepdyn/common/error.hpp"
#include "sepdyn/sim/state_history.hpp"

namespace sepdyn {
namespace {

// Adds an event's records to the run's. Switches repeated at one instant (an event, then the
// modes it leads to) are one event per contact: the first's modes and force before, the last's
// after, the impulses and losses summed; one that ends where it began is dropped.
void append_events(std::vector<ContactEvent>& events, const std::vector<ContactEvent>& records) {
  for (const ContactEvent& r : records) {
    auto same = std::find_if(events.rbegin(), events.rend(), [&r](const ContactEvent& e) {
      return e.contact == r.contact && std::abs(e.time - r.time) < 1e-10;
    });
    if (same == events.rend()) {
      events.push_back(r);
      continue;
    }
    ContactEvent& e = *same;
    e.to = r.to;
    e.slip_to = r.slip_to;
    e.impulse += r.impulse;
    e.energy_lost += r.energy_lost;
    if (!r.note.empty()) e.note = r.note;
    const bool impacted = e.impulse != Vector2::Zero();
    e.kind = name_event(e.kind, e.from, e.slip_from, e.to, e.slip_to, impacted);
    const EventKind happened = transition_kind(e.from, e.slip_from, e.to, e.slip_to);
    if (happened == EventKind::None && !impacted) events.erase(std::next(same).base());
  }
}

// The times the run lands on and restarts its solver at, so that no step, and no multistep
// history, straddles one:
// - where a delay carries a discontinuity forward: a restart (the start, an event) at t0 leaves
//   a jump in x' there, which the delayed feedback repeats, one derivative smoother, at t0 + tau,
//   t0 + 2 tau, ... (and at sums of different delays), the first kOrders of them;
// - with BDF's unit-scaled Jacobian, where an input of time starts or stops moving
//   (System::input_breakpoints): with an accurate Jacobian BDF's steps through a quiet stretch
//   are long enough to pass over a platform's short ramp.
class Breakpoints {
 public:
  // inputs sorted, as System::input_breakpoints gives them
  Breakpoints(std::vector<double> delays, std::vector<double> inputs)
      : delays_(std::move(delays)), inputs_(std::move(inputs)) {
    SEPDYN_DEMAND(std::is_sorted(inputs_.begin(), inputs_.end()));
  }
  // none at all: the solver runs without a stop time
  bool none() const { return delays_.empty() && inputs_.empty(); }
  void add_restart(double t0) {
    add_sums(t0, 0);
    std::sort(delayed_.begin(), delayed_.end());
  }
  // the next delayed discontinuity or input breakpoint after t (those up to t are dropped), or
  // infinity
  double next(double t) { return std::min(next_after(delayed_, t), next_after(inputs_, t)); }

 private:
  static constexpr int kOrders = 3;
  static double next_after(std::vector<double>& times, double t) {
    const double eps = 1e-12 * std::max(1.0, std::abs(t));
    times.erase(times.begin(), std::upper_bound(times.begin(), times.end(), t + eps));
    return times.empty() ? INFINITY : times.front();
  }
  void add_sums(double t, int depth) {
    if (depth == kOrders) return;
    for (double d : delays_) {
      delayed_.push_back(t + d);
      add_sums(t + d, depth + 1);
    }
  }
  std::vector<double> delays_;
  std::vector<double> delayed_, inputs_;  // pending, sorted
};

}  // namespace

namespace {

// The columns of the stop conditions, checked against the trajectory's names.
std::vector<std::size_t> stop_columns(const std::vector<StopCondition>& stops,
                                      const Trajectory& tr) {
  std::vector<std::size_t> columns;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string field = "simulation.stop_when[" + std::to_string(i) + "]";
    const auto& names = tr.names();
    const auto found = std::find(names.begin(), names.end(), stops[i].column);
    if (found == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(field + ".column = " + stops[i].column +
                       ": not a column of this run (columns: " + known + ")");
    }
    check_input(stops[i].below < stops[i].above, field + ".below", stops[i].below,
                "must be below `above` (" + std::to_string(stops[i].above) + ")");
    columns.push_back(static_cast<std::size_t>(found - names.begin()));
  }
  return columns;
}

// The first stop condition the last sample meets, described; empty if none.
std::string met_stop(const std::vector<StopCondition>& stops,
                     const std::vector<std::size_t>& columns,
                     const Trajectory& tr) {
  const std::size_t row = tr.num_rows() - 1;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const double v = tr.at(row, columns[i]);
    const bool below = v < stops[i].below;
    const bool above = v > stops[i].above;
    if (!below && !above) continue;
    std::ostringstream out;
    out << stops[i].column << " = " << v << (below ? " < " : " > ")
        << (below ? stops[i].below : stops[i].above) << " (simulation.stop_when[" << i << "])";
    return out.str();
  }
  return {};
}

}  // namespace

namespace {

// Every check of check_simulation_options but the columns' names, which make_trajectory makes
// (simulate makes its table next). A message is put together only when its check fails: a sweep
// checks every run.
void check_run_options(const System& system, const SimulationOptions& options) {
  check_input(std::isfinite(options.start_time), "simulation.start_time", options.start_time,
              "must be finite (s)");
  check_input(std::isfinite(options.end_time) && options.end_time > options.start_time,
              "simulation.end_time", options.end_time, "must be finite and > start_time (s)");
  check_input(std::isfinite(options.output_interval) && options.output_interval > 0.0,
              "simulation.output_interval", options.output_interval, "must be finite and > 0 (s)");
  check_input(options.max_switches_at_one_instant >= 0, "max_switches_at_one_instant",
              options.max_switches_at_one_instant, "must be >= 0");
  const double t0 = options.start_time, t1 = options.end_time, dt = options.output_interval;
  const double count = std::floor((t1 - t0) / dt + 1e-9);
  const auto fail = [](const char* field, double value, const std::string& rule) {
    throw InputError(detail::field_message(field, value, rule));
  };
  if (!(count < 9e18)) {  // the span's fault as much as the interval's: both are named
    std::ostringstream span;
    span.precision(15);
    span << "gives too many samples over the run from start_time " << t0 << " s to end_time " << t1
         << " s";
    fail("simulation.output_interval", dt, span.str());
  }
  if (options.max_samples > 0.0 && count > options.max_samples) {
    const std::size_t columns = make_trajectory(system).num_columns();
    fail("simulation.output_interval", dt,
         "gives " + std::to_string(static_cast<long long>(count)) +
             " samples over the run, more than the limit of " +
             std::to_string(static_cast<long long>(options.max_samples)) + " (about " +
             std::to_string(static_cast<long long>(count * static_cast<double>(columns) * 8e-6)) +
             " MB in memory); raise the interval or run with --allow-large");
  }
  // an interval lost in the start time's rounding would never advance the run
  if (!(t0 + dt > t0 && t1 - dt < t1)) {
    fail("simulation.output_interval", dt,
         "is below the resolution of the run's times (start_time " + std::to_string(t0) +
             " s): time could not advance");
  }
  if (options.integrator.kind == IntegratorKind::OdeintDopri5 &&
      !system.controller().delays().empty()) {
    // a delay reads the past between steps, as x and x' of the solver's interpolant; Odeint's
    // dense output gives x only
    throw InputError(detail::field_message(
        "simulation.integrator", "'odeint-dopri5'",
        "cannot integrate delayed feedback (the controller has a delay): use cvode-bdf, "
        "cvode-adams or arkode-erk"));
  }
  for (double d : system.controller().delays()) {
    if (!(d < t1 - t0))
      fail("controller.delay", d,
           "must be shorter than the run (" + std::to_string(t1 - t0) + " s)");
  }
  check_input(options.integrator.kind != IntegratorKind::Rk4 ||
                  (t1 - t0) / options.integrator.fixed_step < 1e12,
              "simulation.step", options.integrator.fixed_step,
              "gives more than 1e12 RK4 steps over the run");
}

}  // namespace

void check_simulation_options(const System& system,
                              const SimulationOptions& options,
                              bool columns) {
  check_run_options(system, options);
  if (columns) (void)make_trajectory(system);  // a coordinate named `time` clashes: it throws
}

Simulator::Simulator(const System& system)
    : system_(system),
      columns_(make_trajectory(system)),
      blank_(system.make_workspace()),
      ws_(blank_) {}

Simulator::~Simulator() = default;

SimulationResult simulate(const System& system,
                          const Eigen::VectorXd& x0,
                          const SimulationOptions& options,
                          const ProgressFn& progress) {
  return Simulator(system).run(x0, options, progress);
}

SimulationResult Simulator::run(const Eigen::VectorXd& x0,
                                const SimulationOptions& options,
                                const ProgressFn& progress) {
  const System& system = system_;
  check_run_options(system, options);  // and make_trajectory, made once, the columns' names
  if (x0.size() != system.state_size()) {
    throw InputError(
        detail::field_message("initial state", x0.size(),
                              "expected " + std::to_string(system.state_size()) + " entries"));
  }
  for (int i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0[i])) {
      throw InputError(detail::field_message(
          "initial state", x0[i],
          "entry " + std::to_string(i) +
              " (of the integrated coordinates, rates and integrals) must be finite"));
    }
  }
  const auto start = std::chrono::steady_clock::now();
  SimulationResult result;
  result.trajectory = columns_;
  // the samples' rows at once (a growing table is copied and its new pages faulted in at each
  // doubling), up to 64 MB; the run may add a few more, or stop early
  const double expected =
      std::floor((options.end_time - options.start_time) / options.output_interval + 1e-9) + 2.0;
  result.trajectory.reserve_rows(static_cast<std::size_t>(std::min(
      expected,
      8e6 / static_cast<double>(std::max<std::size_t>(1, result.trajectory.num_columns())))));
  const std::vector<std::size_t> stop_at = stop_columns(options.stop_when, result.trajectory);
  for (const std::string& c : options.columns) (void)result.trajectory.column(c);  // or throws
  std::vector<std::string> computed = options.columns;  // and what the stop conditions read
  if (!computed.empty())
    for (const StopCondition& c : options.stop_when) computed.push_back(c.column);
  const SampleGroups groups = sample_groups(system, computed);
  // the run starts from the blank workspace, whatever the last one left (a kept null basis, a
  // profile sample, the modes): its numbers are a fresh run's
  ws_ = blank_;
  Workspace& ws = ws_;
  IntegratorOptions integrator_options = options.integrator;
  integrator_options.interrupt = options.interrupt;  // stops within a step, not at a sample
  // delayed feedback: steps shorter than the shortest delay, so that a delayed time falls among
  // the steps already taken (docs/senses.md)
  const std::vector<double> delays = system.controller().delays();
  if (!delays.empty()) {
    const double shortest = *std::min_element(delays.begin(), delays.end());
    auto& o = integrator_options;
    o.max_step = o.max_step > 0.0 ? std::min(o.max_step, shortest) : shortest;
    o.fixed_step = std::min(o.fixed_step, shortest);
  }
  if (!integrator_ || !(integrator_options == made_with_) || !integrator_->resets_as_new()) {
    integrator_ = make_integrator(system, integrator_options);
    made_with_ = integrator_options;
    ++integrators_made_;
  } else {
    integrator_->workspace() = blank_;  // and its reset, below, clears the rest
  }
  Integrator* const integrator = integrator_.get();
  // however the run ends (an InputError from its start too), nothing of it stays pointed to
  struct Detach {
    Simulator& simulator;
    ~Detach() {
      simulator.ws_.past = nullptr;
      if (simulator.integrator_) {
        simulator.integrator_->record_steps(nullptr);
        simulator.integrator_->workspace().past = nullptr;
      }
    }
  } detach{*this};
  // the counters are the solver's since it was made: the run's are the difference
  const IntegratorStats before = integrator->stats();
  const long evaluations_before = integrator->workspace().evaluations;
  const double t0 = options.start_time, t1 = options.end_time, dt = options.output_interval;
  std::unique_ptr<StateHistory> history;
  const bool lands_on_inputs = integrator_options.kind == IntegratorKind::CvodeBdf &&
                               integrator_options.jacobian == BdfJacobian::UnitScaled;
  Breakpoints breakpoints(delays,
                          lands_on_inputs ? system.input_breakpoints() : std::vector<double>{});
  if (!delays.empty()) {
    const double longest = *std::max_element(delays.begin(), delays.end());
    history = std::make_unique<StateHistory>(system, 2.0 * longest);
  }
  integrator->record_steps(history.get());
  integrator->workspace().past = ws.past = history.get();
  Eigen::VectorXd x = x0;
  Eigen::VectorXd xdot(x0.size());
  // after a (re)start at t: the history's point there (the right limit at an impact), the
  // discontinuities it carries forward, and the next one as the solver's stop time
  auto restart_history = [&](double t_restart) {
    if (history) {
      if (!system.derivative(t_restart, x.data(), xdot.data(), ws)) {
        throw SimulationError(
            "at t = " + std::to_string(t_restart) +
                " s: the dynamics could not be evaluated (singular or non-finite)",
            t_restart);
      }
      history->record(t_restart, x.data(), xdot.data());
      breakpoints.add_restart(t_restart);
    }
    if (!breakpoints.none()) integrator->set_stop_time(std::min(breakpoints.next(t_restart), t1));
  };
  const double count = std::floor((t1 - t0) / dt + 1e-9);
  const long samples = static_cast<long>(count);
  double t = t0;
  try {
    // the past before the start, before anything evaluates the dynamics: the mode search and
    // the solver's reset read it too
    if (history) history->start(t0, x.data(), options.initial_history);
    integrator->reset(t0, x);
    // modes that cannot hold at the start (a foot that would pull, a shear outside the cone)
    // become the consistent ones, as an event at the start
    // (and a contact given as sliding takes its slip direction from the start's velocity)
    const ModeSet given = integrator->workspace().modes;
    result.events = resolve_initial_modes(system, integrator->workspace(), t0, x);
    if (integrator->workspace().modes != given) integrator->reset(t0, x);
    ws.modes = integrator->workspace().modes;
    // the controller's filters start on their signals there, and the past holds them so
    if (system.num_controller_states() > 0) {
      if (!system.start_controller_states(t0, x.data(), ws)) {
        throw SimulationError("at t = " + std::to_string(t0) +
                                  " s: the dynamics could not be evaluated (singular or "
                                  "non-finite)",
                              t0);
      }
      if (history) history->start(t0, x.data(), options.initial_history);
      integrator->reset(t0, x);
    }
    restart_history(t0);
    record_sample(system, t0, x, ws, result.trajectory, groups);
    if (options.on_sample) options.on_sample(result.trajectory);
    result.stopped_by = met_stop(options.stop_when, stop_at, result.trajectory);
    result.stopped_at_event = options.stop_at_first_event && !result.events.empty();
    // a run of switches without time advancing is a chattering loop, not physics
    int switches_here = 0;
    double last_event = -INFINITY;
    for (long i = 1; !result.stopped_at_event && result.stopped_by.empty() && i <= samples + 1;
         ++i) {
      // the last sample lands on end_time even when it is not a multiple of the interval
      const double next = i <= samples ? t0 + static_cast<double>(i) * dt : t1;
      const double eps = 1e-12 * std::max(1.0, std::abs(next));
      if (next <= t + eps) continue;
      while (true) {
        const double breakpoint = breakpoints.next(t);
        const bool to_breakpoint = breakpoint < next - eps;
        const AdvanceResult a = integrator->advance(to_breakpoint ? breakpoint : next, x);
        if (!a.event && to_breakpoint) {
          // a discontinuity a delay carried forward, or an input's start or end: the solver
          // starts afresh past it
          t = breakpoint;
          integrator->reset(t, x);
          integrator->set_stop_time(std::min(breakpoints.next(t), t1));
          continue;
        }
        if (!a.event) break;
        Workspace& iws = integrator->workspace();
        if (options.stop_at_first_event) {
          // record what triggered, without resolving the new modes
          ws.modes = iws.modes;
          record_sample(system, a.time, x, ws, result.trajectory, groups);
          if (options.on_sample) options.on_sample(result.trajectory);
          const std::vector<int>& found = integrator->events_found();
          for (int f = 0; f < static_cast<int>(found.size()); ++f) {
            if (found[static_cast<std::size_t>(f)] == 0) continue;
            const auto c = static_cast<std::size_t>(f / kEventsPerContact);
            ContactEvent e;
            e.time = a.time;
            e.contact = system.contacts()[c].spec.name;
            e.kind = system.event_kind(ws.modes, f);
            e.from = e.to = ws.modes.mode[c];
            e.force = ws.constrained.contact_force[c];
            result.events.push_back(e);
          }
          result.stopped_at_event = true;
          break;
        }
        const auto records = switch_modes(system, iws, a.time, x, integrator->events_found());
        append_events(result.events, records);
        switches_here = std::abs(a.time - last_event) < 1e-10 ? switches_here + 1 : 1;
        last_event = a.time;
        if (switches_here > options.max_switches_at_one_instant) {
          throw SimulationError(
              "at t = " + std::to_string(a.time) + " s: the contact modes chatter (" +
                  std::to_string(switches_here) + " switches without time advancing)",
              a.time);
        }
        integrator->reset(a.time, x);
        ws.modes = iws.modes;
        restart_history(a.time);
        t = a.time;
        if (next - a.time <= eps) break;  // the event fell on the output time itself
      }
      if (result.stopped_at_event) break;
      t = next;
      // a breakpoint on the output time was landed on as the solver's stop time: the next one
      // is its stop time now
      if (lands_on_inputs && !breakpoints.none())
        integrator->set_stop_time(std::min(breakpoints.next(t), t1));
      // a sample where the integrator last evaluated the system (the event functions at a step's
      // end that fell on the output time) reuses that evaluation
      if (const Workspace* held = integrator->evaluation_at(t, x)) {
        append_sample(system, t, x.data(), *held, result.trajectory, groups);
      } else {
        // (ws holds the integrator's modes: they change only at the start and at events, and
        // ws takes them there)
        record_sample(system, t, x, ws, result.trajectory, groups);
      }
      if (options.on_sample) options.on_sample(result.trajectory);
      if (!options.stop_when.empty())
        result.stopped_by = met_stop(options.stop_when, stop_at, result.trajectory);
      if (progress) progress(t, t1);
      if (options.interrupt && options.interrupt->load()) {  // between steps (RK4's last one)
        throw SimulationError("interrupted at t = " + std::to_string(t) + " s", t);
      }
    }
    result.completed = true;
  } catch (const SimulationError& e) {
    result.error = e.what();
    result.failed_at = e.time();
    result.interrupted = options.interrupt && options.interrupt->load();
  }
  const IntegratorStats after = integrator->stats();
  result.stats.steps = after.steps - before.steps;
  result.stats.rhs_evaluations = after.rhs_evaluations - before.rhs_evaluations;
  result.stats.error_test_failures = after.error_test_failures - before.error_test_failures;
  // the integrator's evaluations (its solver's, the event checks', the mode switches') and the
  // samples' that could not share one
  result.stats.model_evaluations =
      integrator->workspace().evaluations - evaluations_before + ws.evaluations;
  if (!result.completed) integrator_.reset();  // a solver that failed is not trusted again
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sepdyn
