#include "sepdyn/control/controller.hpp"

#include <cmath>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

void ZeroController::compute(const ControlInput& in, VectorU& u) const {
  u.setZero(in.model.num_actuators());
}

LinearFeedback::LinearFeedback(const Model& model,
                               Eigen::MatrixXd kp,
                               Eigen::MatrixXd kd,
                               Eigen::VectorXd reference,
                               Eigen::VectorXd offset,
                               double delay)
    : kp_(std::move(kp)),
      kd_(std::move(kd)),
      reference_(std::move(reference)),
      offset_(std::move(offset)),
      delay_(delay) {
  check_input(std::isfinite(delay) && delay >= 0.0, "controller.delay", delay,
              "must be finite and >= 0 (s)");
  const auto nu = model.num_actuators(), n = model.num_coordinates();
  const std::string size = std::to_string(nu) + " x " + std::to_string(n);
  check_input(kp_.rows() == nu && kp_.cols() == n, "controller.kp",
              std::to_string(kp_.rows()) + " x " + std::to_string(kp_.cols()),
              "expected (actuators x coordinates) = " + size);
  check_input(kd_.rows() == nu && kd_.cols() == n, "controller.kd",
              std::to_string(kd_.rows()) + " x " + std::to_string(kd_.cols()),
              "expected (actuators x coordinates) = " + size);
  check_input(reference_.size() == n, "controller.reference", reference_.size(),
              "expected one entry per coordinate (" + std::to_string(n) + ")");
  check_input(offset_.size() == nu, "controller.offset", offset_.size(),
              "expected one entry per actuator (" + std::to_string(nu) + ")");
  check_input(kp_.allFinite() && kd_.allFinite() && reference_.allFinite() && offset_.allFinite(),
              "controller", "non-finite gain", "every gain and reference must be finite");
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < nu; ++i) {
      if (kp_(i, j) != 0.0 || kd_(i, j) != 0.0) {
        gains_.push_back({static_cast<int>(i), static_cast<int>(j), kp_(i, j), kd_(i, j), -1});
      }
    }
  }
}

void LinearFeedback::compute(const ControlInput& in, VectorU& u) const {
  const VectorN* q = &in.data.q;
  const VectorN* qd = &in.data.qd;
  VectorN q_past, qd_past;  // fixed capacity: no allocation
  if (delay_ > 0.0 && in.past != nullptr) {
    in.past->at(in.time, in.time - delay_, q_past, qd_past);
    q = &q_past;
    qd = &qd_past;
  }
  // the non-zero gains only: a hip controller leaves the root and base columns empty
  u = offset_;
  for (const Gain& g : gains_) {
    double target = reference_[g.coordinate], target_rate = 0.0;
    if (g.plan >= 0) {
      const ProfileSample s = plans_[static_cast<std::size_t>(g.plan)].second.sample(in.time);
      target = s.value;
      target_rate = s.rate;
    }
    u[g.actuator] -=
        g.kp * ((*q)[g.coordinate] - target) + g.kd * ((*qd)[g.coordinate] - target_rate);
  }
  if (senses_.empty() || in.states == nullptr) return;
  VectorN w_past, wd_past;  // fixed capacity: no allocation
  const double* w = in.states;
  if (delay_ > 0.0 && in.past != nullptr) {
    in.past->states_at(in.time, in.time - delay_, w_past, wd_past);
    w = w_past.data() + in.state_offset;
  }
  for (std::size_t i = 0; i < senses_.size(); ++i)
    u[senses_[i].actuator] -= senses_[i].gain * (w[i] - senses_[i].reference);
}

void LinearFeedback::add_sense(Sense sense, const std::string& field) {
  check_input(sense.actuator >= 0 && sense.actuator < offset_.size(), field + ".actuator",
              sense.actuator, "expected an actuator index below " + std::to_string(offset_.size()));
  check_input(std::isfinite(sense.gain), field + ".gain", sense.gain, "must be finite");
  check_input(std::isfinite(sense.reference), field + ".reference", sense.reference,
              "must be finite");
  check_input(std::isfinite(sense.time_constant) && sense.time_constant > 0.0,
              field + ".time_constant", sense.time_constant,
              "must be > 0 (s): a receptor's lag; make it short for a sense that follows closely");
  senses_.push_back(std::move(sense));
}

std::vector<std::pair<std::string, std::string>> LinearFeedback::state_columns() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Sense& s : senses_) out.emplace_back(s.name + ".sensed", s.unit);
  return out;
}

std::vector<SolvedSignal> LinearFeedback::solved_signals() const {
  std::vector<SolvedSignal> out;
  for (const Sense& s : senses_) out.push_back(s.signal);
  return out;
}

void LinearFeedback::state_rates(const ControlInput& in,
                                 const double* signals,
                                 double* rates) const {
  for (std::size_t i = 0; i < senses_.size(); ++i) {
    const double w = in.states[i];
    // an unloaded foot has no centre of pressure: the sense holds what it had
    rates[i] = std::isnan(signals[i]) ? 0.0 : (signals[i] - w) / senses_[i].time_constant;
  }
}

void LinearFeedback::initial_states(const ControlInput& /*in*/,
                                    const double* signals,
                                    double* states) const {
  for (std::size_t i = 0; i < senses_.size(); ++i)
    states[i] = std::isnan(signals[i]) ? senses_[i].reference : signals[i];
}

void LinearFeedback::plan(int k, MotionProfile plan) {
  check_input(k >= 0 && k < reference_.size(), "controller.reference", k,
              "expected a coordinate index below " + std::to_string(reference_.size()));
  int index = -1;
  for (std::size_t i = 0; i < plans_.size(); ++i)
    if (plans_[i].first == k) index = static_cast<int>(i);
  if (index < 0) {
    index = static_cast<int>(plans_.size());
    plans_.emplace_back(k, std::move(plan));
  } else {
    plans_[static_cast<std::size_t>(index)].second = std::move(plan);
  }
  for (Gain& g : gains_)
    if (g.coordinate == k) g.plan = index;
}

std::string LinearFeedback::describe() const {
  const std::string planned = plans_.empty() ? "" : " on a planned reference";
  if (delay_ == 0.0) return "linear state feedback" + planned;
  return "linear state feedback" + planned + " delayed by " + std::to_string(delay_) + " s";
}

std::vector<double> LinearFeedback::breakpoints() const {
  std::vector<double> out;
  for (const auto& [k, plan] : plans_) {  // read at t, not delayed
    const std::vector<double> b = plan.breakpoints();
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

std::vector<double> LinearFeedback::delays() const {
  if (delay_ > 0.0) return {delay_};
  return {};
}

}  // namespace sepdyn
