// Dormand-Prince 5(4) from Boost.Odeint, with its dense output, and sepdyn's event location on
// that output (Boost.Math's TOMS 748). The stepper is compiled with the model: a step costs its
// six evaluations and little else, where the SUNDIALS methods as Debian builds them add their own
// unoptimised bookkeeping (bench/RESULTS.md, session 28). The last stage of a step is the model
// at the step's end, so the event functions there cost no evaluation.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "integrators.hpp"
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;
using Dopri5 = odeint::runge_kutta_dopri5<State>;
using Controlled = odeint::controlled_runge_kutta<Dopri5>;
using DenseOutput = odeint::dense_output_runge_kutta<Controlled>;

// a right-hand side that could not be evaluated, out of Odeint's step (which has no failure
// result) to advance(); `code` is evaluate_rhs's: 1 a non-finite value, -1 unrecoverable
struct EvaluationFailed {
  int code;
};

// Dormand-Prince's evaluations per trial step (its first stage is the last one's)
constexpr int kStagesPerTrial = 6;

class OdeintIntegrator final : public ContextIntegrator {
 public:
  OdeintIntegrator(const System& system, const IntegratorOptions& options)
      : ContextIntegrator(system, options.interrupt),
        options_(options),
        // the error test of SUNDIALS' methods: |error_i| <= atol + rtol |x_i| (a_x = 1, and no
        // term in the step times the derivative), in the max norm
        stepper_(Controlled(Controlled::error_checker_type(
                                options.absolute_tolerance, options.relative_tolerance, 1.0, 0.0),
                            Controlled::step_adjuster_type(options.max_step),
                            Dopri5())) {
    const auto n = static_cast<std::size_t>(system.state_size());
    start_.assign(n, 0.0);
    probe_.assign(n, 0.0);
    slope_.assign(n, 0.0);
    pending_state_.assign(n, 0.0);
    const auto ne = system.num_events();
    g_lo_.setZero(ne);
    g_hi_.setZero(ne);
    g_probe_.setZero(ne);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    SEPDYN_DEMAND(static_cast<std::size_t>(x0.size()) == start_.size());
    std::copy(x0.data(), x0.data() + x0.size(), start_.begin());
    context_.holds_evaluation = false;  // the modes may have changed
    context_.message.clear();
    context_.failures = 0;
    context_.interrupted = false;
    t_ = stepped_to_ = t0;
    pending_ = false;
    if (g_lo_.size() > 0) events_at(t0, start_, g_lo_);
    double h = 0.0;
    try {
      h = first_step(t0);
    } catch (const EvaluationFailed&) {
      fail(t0);
    }
    stepper_.initialize(start_, t0, h);
  }

  AdvanceResult advance(double t, Eigen::VectorXd& x) override {
    context_.failures = 0;
    for (long k = 0;; ++k) {
      if (pending_ && pending_time_ <= t) {  // a root found past an earlier output time
        pending_ = false;
        return finish_at(pending_time_, pending_state_, x, true);
      }
      if (stepped_to_ >= t) {  // the last step reached past t: interpolate back
        if (stepped_to_ == t) return finish_at(t, stepper_.current_state(), x, false);
        stepper_.calc_state(t, probe_);
        return finish_at(t, probe_, x, false);
      }
      if (k == options_.max_steps)
        throw too_much_work("odeint-dopri5", options_.max_steps, t, context_.message, t_);
      if (!step() || g_lo_.size() == 0) continue;
      events_at(stepped_to_, stepper_.current_state(), g_hi_);  // the step's last stage
      if (crossed_from_above(g_lo_, g_hi_)) {
        locate(stepper_.previous_time(), stepped_to_);
        pending_ = true;  // returned at once if before t, else after the outputs before it
      } else {
        g_lo_ = g_hi_;
      }
    }
  }

 private:
  // One accepted step (its rejected trials are the error test's failures), or false when a trial
  // met a non-finite value and the step starts again shorter.
  bool step() {
    const double now = stepper_.current_time();
    const long before = stats_.rhs_evaluations;
    try {
      stepper_.do_step([this](const State& x, State& xdot, double t) { rhs(t, x, xdot); });
    } catch (const EvaluationFailed& e) {
      if (e.code < 0) fail(now);
      // a non-finite value in a trial step: the step again, a quarter as long (evaluate_rhs
      // turns too many within one output interval into the model's fault)
      start_ = stepper_.current_state();
      stepper_.initialize(start_, now, 0.25 * stepper_.current_time_step());
      return false;
    } catch (const std::runtime_error& e) {  // Odeint's: the step size could not be adjusted
      throw SimulationError("odeint-dopri5 failed at t = " + std::to_string(now) +
                                " s: " + e.what() + " " + context_.message,
                            now);
    }
    const long trials = (stats_.rhs_evaluations - before) / kStagesPerTrial;
    stats_.error_test_failures += std::max(0L, trials - 1);
    ++stats_.steps;
    stepped_to_ = stepper_.current_time();
    return true;
  }

  // a right-hand side that failed for good (or the interrupt) as the run's SimulationError
  [[noreturn]] void fail(double now) const {
    if (context_.interrupted) {
      throw SimulationError("interrupted at t = " + std::to_string(t_) + " s", t_);
    }
    throw SimulationError("odeint-dopri5 failed " + context_.message, now);
  }

  void rhs(double t, const State& x, State& xdot) {
    if (!context_.holds(t, x.data())) ++stats_.rhs_evaluations;  // counts real evaluations
    const int flag = evaluate_rhs(context_, t, x.data(), xdot.data());
    if (flag != 0) throw EvaluationFailed{flag};
  }

  void events_at(double t, const State& x, Eigen::VectorXd& g) {
    if (evaluate_events(context_, t, x.data(), g.data()) != 0) {
      throw SimulationError("odeint-dopri5 failed " + context_.message, t);
    }
  }

  // The first root in (lo, hi] of the functions that crossed over the step, on the dense
  // output: the root of their least value, which is positive at lo and not at hi. Ends with the
  // root's time and state in pending_time_ and pending_state_, and the functions that crossed by
  // then marked -1 in context_.events.
  void locate(double lo, double hi) {
    auto least = [&](const Eigen::VectorXd& g) {
      double m = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < g_lo_.size(); ++i)
        if (g_lo_[i] > 0.0 && g_hi_[i] <= 0.0) m = std::min(m, g[i]);
      return m;
    };
    auto at = [&](double tau) {
      stepper_.calc_state(tau, probe_);
      events_at(tau, probe_, g_probe_);
      return least(g_probe_);
    };
    const double f_lo = least(g_lo_), f_hi = least(g_hi_);
    // CVODE's resolution of a root: 100 units of round-off in the time and the step
    const double resolution =
        100.0 * std::numeric_limits<double>::epsilon() * (std::abs(hi) + (hi - lo));
    double root = hi;
    if (f_hi < 0.0) {
      std::uintmax_t iterations = 100;
      const auto bracket = boost::math::tools::toms748_solve(
          at, lo, hi, f_lo, f_hi,
          [resolution](double a, double b) { return std::abs(b - a) <= resolution; }, iterations);
      root = bracket.second;  // the end where the least value is not positive
    }
    stepper_.calc_state(root, probe_);
    events_at(root, probe_, g_probe_);
    bool any = false;
    for (Eigen::Index i = 0; i < g_lo_.size(); ++i) {
      const bool c = g_lo_[i] > 0.0 && g_probe_[i] <= 0.0;
      context_.events[static_cast<std::size_t>(i)] = c ? -1 : 0;
      any = any || c;
    }
    if (!any) {  // the root's own side read positive again: the step's end, where they crossed
      root = hi;
      probe_ = stepper_.current_state();
      for (Eigen::Index i = 0; i < g_lo_.size(); ++i)
        context_.events[static_cast<std::size_t>(i)] = g_lo_[i] > 0.0 && g_hi_[i] <= 0.0 ? -1 : 0;
    }
    pending_time_ = root;
    pending_state_ = probe_;
  }

  AdvanceResult finish_at(double t, const State& state, Eigen::VectorXd& x, bool event) {
    x = Eigen::Map<const Eigen::VectorXd>(state.data(), static_cast<Eigen::Index>(state.size()));
    t_ = t;
    return {t, event};
  }

  // The starting step of Hairer, Norsett and Wanner (Solving ODEs I, II.4): a step whose
  // explicit Euler increment and second-derivative estimate are a hundredth of the tolerance,
  // in the error test's norm. Two evaluations, at the start and one Euler step on (the first
  // step then evaluates the start again: the context holds one point). A start that cannot be
  // evaluated fails the run; an Euler point that cannot be takes the Euler estimate alone.
  double first_step(double t0) {
    State& f0 = slope_;
    rhs(t0, start_, f0);
    auto norm = [&](const State& v, const State& scale_by) {
      double m = 0.0;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double scale =
            options_.absolute_tolerance + options_.relative_tolerance * std::abs(scale_by[i]);
        m = std::max(m, std::abs(v[i]) / scale);
      }
      return m;
    };
    const double d0 = norm(start_, start_), d1 = norm(f0, start_);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    if (options_.max_step > 0.0) h0 = std::min(h0, options_.max_step);
    for (std::size_t i = 0; i < start_.size(); ++i) probe_[i] = start_[i] + h0 * f0[i];
    State& f1 = pending_state_;  // scratch until a root is found
    try {
      rhs(t0 + h0, probe_, f1);
    } catch (const EvaluationFailed& e) {
      if (e.code < 0 && context_.interrupted) throw;
      return h0;
    }
    for (std::size_t i = 0; i < f1.size(); ++i) f1[i] -= f0[i];
    const double d2 = norm(f1, start_) / h0;
    const double d = std::max(d1, d2);
    double h1 = d <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / d, 1.0 / 5.0);
    double h = std::min(100.0 * h0, h1);
    if (options_.max_step > 0.0) h = std::min(h, options_.max_step);
    return h;
  }

  IntegratorOptions options_;
  DenseOutput stepper_;
  State start_, probe_, slope_, pending_state_;
  Eigen::VectorXd g_lo_, g_hi_, g_probe_;  // event functions: step start, step end, a probe
  double t_ = 0.0;
  double stepped_to_ = 0.0;  // the last step's end
  bool pending_ = false;     // a root found in the last step, not yet returned
  double pending_time_ = 0.0;
};

}  // namespace

std::unique_ptr<Integrator> make_odeint(const System& system, const IntegratorOptions& options) {
  return std::make_unique<OdeintIntegrator>(system, options);
}

}  // namespace sepdyn::detail
