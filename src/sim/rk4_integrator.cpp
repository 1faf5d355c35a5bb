// Classical fixed-step Runge-Kutta 4: a fixed cost per run, for sweeps. Steps are shortened so
// that each output time is hit exactly (no interpolation).

#include <cmath>

#include "integrators.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn::detail {
namespace {

class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(const System& system, const IntegratorOptions& options)
      : context_(system), step_(options.fixed_step) {
    const auto n = system.state_size();
    for (auto* v : {&x_, &k1_, &k2_, &k3_, &k4_, &tmp_}) v->setZero(n);
  }

  void reset(double t0, const Eigen::VectorXd& x0) override {
    SEPDYN_DEMAND(x0.size() == x_.size());
    t_ = t0;
    x_ = x0;
    stats_ = {};
  }

  void advance(double t, Eigen::VectorXd& x) override {
    const double span = t - t_;
    const long steps = std::max(1L, static_cast<long>(std::ceil(span / step_ - 1e-9)));
    const double h = span / static_cast<double>(steps);
    for (long i = 0; i < steps; ++i) {
      const double t0 = t_;
      eval(t0, x_, k1_);
      tmp_ = x_ + 0.5 * h * k1_;
      eval(t0 + 0.5 * h, tmp_, k2_);
      tmp_ = x_ + 0.5 * h * k2_;
      eval(t0 + 0.5 * h, tmp_, k3_);
      tmp_ = x_ + h * k3_;
      eval(t0 + h, tmp_, k4_);
      x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
      t_ = (i + 1 == steps) ? t : t0 + h;
      ++stats_.steps;
    }
    x = x_;
  }

  IntegratorStats stats() const override { return stats_; }

 private:
  void eval(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    ++stats_.rhs_evaluations;
    if (evaluate_rhs(context_, t, x.data(), xdot.data()) != 0) {
      throw SimulationError("RK4 failed " + context_.message, t);
    }
  }

  RhsContext context_;
  double step_;
  double t_ = 0.0;
  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, tmp_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4(const System& system, const IntegratorOptions& options) {
  return std::make_unique<Rk4Integrator>(system, options);
}

}  // namespace sepdyn::detail
