#include "sepdyn/control/sensory.hpp"

#include <algorithm>
#include <cmath>

#include "sepdyn/common/error.hpp"
#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {

const char* to_string(Channel channel) {
  switch (channel) {
    case Channel::Vestibular:
      return "vestibular";
    case Channel::Proprioceptive:
      return "proprioceptive";
    case Channel::Visual:
      return "visual";
  }
  return "?";
}

void apply_deficit(const std::string& name, SensorySpec& spec, const std::string& field) {
  auto& vestibular = spec.channels[static_cast<int>(Channel::Vestibular)];
  auto& proprioceptive = spec.channels[static_cast<int>(Channel::Proprioceptive)];
  auto& visual = spec.channels[static_cast<int>(Channel::Visual)];
  if (name == "vestibular-loss") {
    vestibular.weight = 0.0;
  } else if (name == "eyes-closed") {
    visual.weight = 0.0;
  } else if (name == "neuropathy") {
    proprioceptive.weight *= 0.5;
    proprioceptive.delay += 0.04;
  } else if (name == "slowed-reflexes") {
    for (ChannelSpec& c : spec.channels) c.delay += 0.05;
  } else {
    throw InputError(detail::field_message(
        field, "'" + name + "'",
        "expected one of vestibular-loss, eyes-closed, neuropathy, slowed-reflexes"));
  }
}

namespace {

double body_angle(const Model& model, Data& data, const Eigen::VectorXd& q, int body) {
  forward_kinematics(model, data, q, Eigen::VectorXd::Zero(q.size()));
  return data.bodies[static_cast<std::size_t>(body)].angle;
}

}  // namespace

SensoryFeedback::SensoryFeedback(const Model& model, SensorySpec spec, double start, double end)
    : spec_(std::move(spec)) {
  actuator_ = model.actuator_index(spec_.actuator, "controller.actuator");
  if (spec_.body.empty()) spec_.body = model.actuators()[actuator_].body;
  const int body = model.body_index(spec_.body, "controller.body");
  check_input(std::isfinite(spec_.kp) && spec_.kp >= 0.0, "controller.kp", spec_.kp,
              "must be finite and >= 0 (N m/rad)");
  check_input(std::isfinite(spec_.kd) && spec_.kd >= 0.0, "controller.kd", spec_.kd,
              "must be finite and >= 0 (N m s/rad)");
  check_input(std::isfinite(spec_.upright), "controller.upright", spec_.upright,
              "must be finite (rad)");
  for (int c = 0; c < kChannels; ++c) {
    const ChannelSpec& ch = spec_.channels[static_cast<std::size_t>(c)];
    const std::string field = std::string("controller.channels.") + to_string(Channel(c));
    check_input(std::isfinite(ch.weight) && ch.weight >= 0.0, field + ".weight", ch.weight,
                "must be finite and >= 0");
    check_input(std::isfinite(ch.delay) && ch.delay >= 0.0, field + ".delay", ch.delay,
                "must be finite and >= 0 (s)");
    if (ch.noise.psd != 0.0)
      noise_[static_cast<std::size_t>(c)] = SensorNoise(ch.noise, start, end, field + ".noise");
  }
  if (!spec_.passive_coordinate.empty()) {
    passive_ = model.coordinate_index(spec_.passive_coordinate, "controller.passive.coordinate");
    check_input(std::isfinite(spec_.stiffness) && spec_.stiffness >= 0.0,
                "controller.passive.stiffness", spec_.stiffness, "must be finite and >= 0");
    check_input(std::isfinite(spec_.damping) && spec_.damping >= 0.0, "controller.passive.damping",
                spec_.damping, "must be finite and >= 0");
  }
  const SensorySpec::TorqueFeedback& tf = spec_.torque_feedback;
  check_input(std::isfinite(tf.gain), "controller.torque_feedback.gain", tf.gain,
              "must be finite (rad/(N m))");
  if (tf.gain != 0.0) {
    check_input(std::isfinite(tf.time_constant) && tf.time_constant > 0.0,
                "controller.torque_feedback.time_constant", tf.time_constant, "must be > 0 (s)");
    check_input(std::isfinite(tf.delay) && tf.delay >= 0.0, "controller.torque_feedback.delay",
                tf.delay, "must be finite and >= 0 (s)");
  }
  // the angle maps: from unit steps of each coordinate, checked at a general configuration
  const int n = model.num_coordinates();
  Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (auto [map, index] : {std::pair{&body_, body}, std::pair{&base_, 0}}) {
    map->offset = body_angle(model, data, zero, index);
    map->gradient = VectorN::Zero(n);
    for (int k = 0; k < n; ++k) {
      map->gradient[k] = body_angle(model, data, Eigen::VectorXd::Unit(n, k), index) - map->offset;
    }
    Eigen::VectorXd probe(n);
    for (int k = 0; k < n; ++k) probe[k] = 0.3 + 0.17 * k;
    const double predicted = map->offset + map->gradient.dot(probe);
    check_input(std::abs(body_angle(model, data, probe, index) - predicted) < 1e-9,
                "controller.body", spec_.body,
                "its angle must be a sum of coordinates (a planar chain)");
  }
}

std::vector<double> SensoryFeedback::breakpoints() const {
  // the scene is read at the visual channel's delayed time: its breakpoints arrive that late
  const ChannelSpec& visual = spec_.channels[static_cast<std::size_t>(Channel::Visual)];
  std::vector<double> out;
  if (visual.weight == 0.0) return out;
  for (const double b : spec_.scene.breakpoints()) out.push_back(b + visual.delay);
  return out;
}

std::vector<double> SensoryFeedback::delays() const {
  std::vector<double> out;
  for (const ChannelSpec& c : spec_.channels) {
    if (c.weight != 0.0 && c.delay > 0.0 && std::find(out.begin(), out.end(), c.delay) == out.end())
      out.push_back(c.delay);
  }
  const SensorySpec::TorqueFeedback& tf = spec_.torque_feedback;
  if (tf.gain != 0.0 && tf.delay > 0.0 && std::find(out.begin(), out.end(), tf.delay) == out.end())
    out.push_back(tf.delay);
  std::sort(out.begin(), out.end());
  return out;
}

void SensoryFeedback::compute(const ControlInput& in, VectorU& u) const {
  u.setZero(in.model.num_actuators());
  double torque = active_torque(in);
  if (passive_ >= 0)
    torque -= spec_.stiffness * in.data.q[passive_] + spec_.damping * in.data.qd[passive_];
  u[actuator_] = torque;
}

std::vector<std::pair<std::string, std::string>> SensoryFeedback::state_columns() const {
  if (num_states() == 0) return {};
  return {{spec_.actuator + ".torque_feedback", "N m"}};
}

void SensoryFeedback::state_rates(const ControlInput& in,
                                  const double* /*signals*/,
                                  double* rates) const {
  const double w = in.states != nullptr ? in.states[0] : 0.0;
  rates[0] = (active_torque(in) - w) / spec_.torque_feedback.time_constant;
}

double SensoryFeedback::active_torque(const ControlInput& in) const {
  double error = 0.0, rate = 0.0;
  VectorN q_past, qd_past;  // fixed capacity: no allocation
  for (int c = 0; c < kChannels; ++c) {
    const ChannelSpec& ch = spec_.channels[static_cast<std::size_t>(c)];
    if (ch.weight == 0.0) continue;
    const VectorN* q = &in.data.q;
    const VectorN* qd = &in.data.qd;
    const double sensed_at = in.time - ch.delay;
    if (ch.delay > 0.0 && in.past != nullptr) {
      in.past->at(in.time, sensed_at, q_past, qd_past);
      q = &q_past;
      qd = &qd_past;
    }
    double angle = body_.offset + body_.gradient.dot(*q);
    double angle_rate = body_.gradient.dot(*qd);
    if (Channel(c) == Channel::Proprioceptive) {
      angle -= base_.offset + base_.gradient.dot(*q);
      angle_rate -= base_.gradient.dot(*qd);
    } else if (Channel(c) == Channel::Visual) {
      const ProfileSample scene = spec_.scene.sample(sensed_at);
      angle -= scene.value;
      angle_rate -= scene.rate;
    }
    error += ch.weight * (angle - spec_.upright + noise_[static_cast<std::size_t>(c)].at(in.time));
    rate += ch.weight * angle_rate;
  }
  const SensorySpec::TorqueFeedback& tf = spec_.torque_feedback;
  if (tf.gain != 0.0) {
    // the filtered torque, read tau_T ago from the solution's history
    double w = in.states != nullptr ? in.states[0] : 0.0;
    if (tf.delay > 0.0 && in.past != nullptr) {
      VectorN past, past_rate;  // fixed capacity: no allocation
      in.past->states_at(in.time, in.time - tf.delay, past, past_rate);
      w = past[in.state_offset];
    }
    error += tf.gain * w;
  }
  return -spec_.kp * error - spec_.kd * rate;
}

}  // namespace sepdyn
