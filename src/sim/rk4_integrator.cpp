// Classical fixed-step Runge-Kutta 4: a fixed cost per run, for sweeps. Steps are shortened so
// that each output time is hit exactly (no interpolation). Events are found by checking the
// event functions after each step and locating a crossing by bisection on re-taken steps from
// the step's start, so the event time does not depend on the output interval.

#include <cmath>

#include "integrators.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

constexpr int kBisections = 60;

class Rk4Integrator final : public ContextIntegrator {
 public:
  Rk4Integrator(const System& system, const IntegratorOptions& options)
      : ContextIntegrator(system, options.interrupt), step_(options.fixed_step) {
    const auto n = system.state_size();
    for (auto* v : {&x_, &k1_, &k2_, &k3_, &k4_, &tmp_, &trial_}) v->setZero(n);
    const auto ne = system.num_events();
    g0_.setZero(ne);
    g1_.setZero(ne);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    SEPDYN_DEMAND(x0.size() == x_.size());
    t_ = t0;
    x_ = x0;
    context_.holds_evaluation = false;  // the modes may have changed
    if (g0_.size() > 0) events_at(t_, x_, g0_);
  }

  AdvanceResult advance(double t, Eigen::VectorXd& x) override {
    const double span = t - t_;
    const long steps = std::max(1L, static_cast<long>(std::ceil(span / step_ - 1e-9)));
    const double h = span / static_cast<double>(steps);
    for (long i = 0; i < steps; ++i) {
      const double t0 = t_;
      const double t1 = (i + 1 == steps) ? t : t0 + h;
      if (history_ != nullptr) {  // the step's start, before its stages read the past
        eval(t0, x_, k1_);
        history_->record(t0, x_.data(), k1_.data());
      }
      step(t0, x_, t1 - t0, trial_);
      ++stats_.steps;
      if (g0_.size() > 0) {
        events_at(t1, trial_, g1_);
        if (crossed_from_above(g0_, g1_)) {
          locate(t0, t1);
          x = x_;
          return {t_, true};
        }
        g0_ = g1_;
      }
      x_ = trial_;
      t_ = t1;
    }
    x = x_;
    return {t_, false};
  }

 private:
  // bisection on the step length from (t0, x_): ends with x_ at the event, t_ its time
  void locate(double t0, double t1) {
    double lo = 0.0, hi = t1 - t0;
    const Eigen::VectorXd start = x_;
    const Eigen::VectorXd g_start = g0_;
    for (int i = 0; i < kBisections && hi - lo > 1e-14 * std::max(1.0, std::abs(t0)); ++i) {
      const double mid = 0.5 * (lo + hi);
      step(t0, start, mid, trial_);
      events_at(t0 + mid, trial_, g1_);
      (crossed_from_above(g_start, g1_) ? hi : lo) = mid;
    }
    step(t0, start, hi, trial_);
    events_at(t0 + hi, trial_, g1_);
    for (Eigen::Index i = 0; i < g1_.size(); ++i) {
      context_.events[static_cast<std::size_t>(i)] = g_start[i] > 0.0 && g1_[i] <= 0.0 ? -1 : 0;
    }
    x_ = trial_;
    t_ = t0 + hi;
    g0_ = g1_;
  }

  void step(double t0, const Eigen::VectorXd& x0, double h, Eigen::VectorXd& out) {
    eval(t0, x0, k1_);
    tmp_ = x0 + 0.5 * h * k1_;
    eval(t0 + 0.5 * h, tmp_, k2_);
    tmp_ = x0 + 0.5 * h * k2_;
    eval(t0 + 0.5 * h, tmp_, k3_);
    tmp_ = x0 + h * k3_;
    eval(t0 + h, tmp_, k4_);
    out = x0 + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

  void events_at(double t, const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    if (evaluate_events(context_, t, x.data(), g.data()) != 0) {
      throw SimulationError("RK4 failed " + context_.message, t);
    }
  }

  void eval(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    if (!context_.holds(t, x.data())) ++stats_.rhs_evaluations;  // counts real evaluations
    if (evaluate_rhs(context_, t, x.data(), xdot.data()) != 0) {
      if (context_.interrupted) {
        throw SimulationError("interrupted at t = " + std::to_string(t_) + " s", t_);
      }
      throw SimulationError("RK4 failed " + context_.message, t);
    }
  }

  double step_;
  double t_ = 0.0;
  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, tmp_, trial_, g0_, g1_;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4(const System& system, const IntegratorOptions& options) {
  return std::make_unique<Rk4Integrator>(system, options);
}

}  // namespace sepdyn::detail
