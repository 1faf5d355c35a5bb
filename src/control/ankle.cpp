#include "sepdyn/control/ankle.hpp"

#include <algorithm>
#include <cmath>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/dynamics.hpp"

namespace sepdyn {

GravitoInertialAnklePd::GravitoInertialAnklePd(const Model& model,
                                               const std::string& actuator,
                                               const std::string& coordinate,
                                               double kp,
                                               double kd,
                                               double upright,
                                               bool gravito_inertial)
    : actuator_(model.actuator_index(actuator, "controller.actuator")),
      coordinate_(model.coordinate_index(coordinate, "controller.coordinate")),
      kp_(kp),
      kd_(kd),
      upright_(upright),
      gravito_inertial_(gravito_inertial) {
  check_input(std::isfinite(kp) && kp >= 0.0, "controller.kp", kp, "must be finite and >= 0");
  check_input(std::isfinite(kd) && kd >= 0.0, "controller.kd", kd, "must be finite and >= 0");
  check_input(std::isfinite(upright), "controller.upright", upright, "must be finite (rad)");
}

double GravitoInertialAnklePd::gravito_inertial_tilt(const Model& model, const Data& data) {
  if (!model.has_spin()) return 0.0;
  const double betad = data.qd[model.spin_index()];
  const Vector2 com = centre_of_mass(model, data);
  return std::atan2(betad * betad * (model.spin_radius() + com.x()), model.gravity());
}

void GravitoInertialAnklePd::compute(const ControlInput& in, VectorU& u) const {
  u.setZero(in.model.num_actuators());
  const double phi = gravito_inertial_ ? gravito_inertial_tilt(in.model, in.data) : 0.0;
  const double error = in.data.q[coordinate_] - (upright_ - phi);
  u[actuator_] = -kp_ * error - kd_ * in.data.qd[coordinate_];
}

SumController::SumController(std::vector<std::unique_ptr<Controller>> parts)
    : parts_(std::move(parts)) {
  state_start_.push_back(0);
  signal_start_.push_back(0);
  for (const auto& c : parts_) {
    state_start_.push_back(state_start_.back() + c->num_states());
    signal_start_.push_back(signal_start_.back() + static_cast<int>(c->solved_signals().size()));
  }
}

ControlInput SumController::part_input(const ControlInput& in, std::size_t i) const {
  ControlInput p = in;
  if (in.states != nullptr) p.states = in.states + state_start_[i];
  p.state_offset = in.state_offset + state_start_[i];
  return p;
}

void SumController::compute(const ControlInput& in, VectorU& u) const {
  u.setZero(in.model.num_actuators());
  VectorU part(in.model.num_actuators());
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    parts_[i]->compute(part_input(in, i), part);
    u += part;
  }
}

int SumController::num_states() const {
  return state_start_.back();
}

std::vector<std::pair<std::string, std::string>> SumController::state_columns() const {
  std::vector<std::pair<std::string, std::string>> all;
  for (const auto& c : parts_)
    for (auto& n : c->state_columns()) all.push_back(std::move(n));
  return all;
}

std::vector<SolvedSignal> SumController::solved_signals() const {
  std::vector<SolvedSignal> all;
  for (const auto& c : parts_)
    for (const SolvedSignal& s : c->solved_signals()) all.push_back(s);
  return all;
}

void SumController::state_rates(const ControlInput& in,
                                const double* signals,
                                double* rates) const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    parts_[i]->state_rates(part_input(in, i), signals + signal_start_[i], rates + state_start_[i]);
  }
}

void SumController::initial_states(const ControlInput& in,
                                   const double* signals,
                                   double* states) const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    parts_[i]->initial_states(part_input(in, i), signals + signal_start_[i],
                              states + state_start_[i]);
  }
}

std::string SumController::describe() const {
  std::string d;
  for (const auto& c : parts_) d += (d.empty() ? "" : " + ") + c->describe();
  return d.empty() ? "none" : d;
}

}  // namespace sepdyn

namespace sepdyn {

std::vector<double> SumController::breakpoints() const {
  std::vector<double> all;
  for (const auto& c : parts_) {
    const std::vector<double> b = c->breakpoints();
    all.insert(all.end(), b.begin(), b.end());
  }
  return all;
}

std::vector<double> SumController::delays() const {
  std::vector<double> all;
  for (const auto& c : parts_) {
    for (double d : c->delays()) {
      if (std::find(all.begin(), all.end(), d) == all.end()) all.push_back(d);
    }
  }
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace sepdyn
