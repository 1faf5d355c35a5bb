#pragma once
/// \file
/// Balance control through the senses (after Peterka, "Sensorimotor integration in human
/// postural control", J. Neurophysiol. 88, 2002): a PD law on a weighted sum of what three
/// channels report about one body's tilt, each with its own delay and noise,
/// \f[ u = -K_p \sum_c w_c (s_c(t - \tau_c) - s^* + n_c(t))
///         - K_d \sum_c w_c \dot s_c(t - \tau_c) - k\,\theta_j - b\,\dot\theta_j \f]
/// - vestibular: the body's angle in the world (the inertial vertical), base motion included;
/// - proprioceptive: the body's angle relative to the support surface (the base's angle);
/// - visual: the body's angle relative to the visual scene, whose angle follows a profile;
/// plus a passive stiffness k and damping b on a joint coordinate, undelayed, and optionally
/// Peterka's slow torque feedback, an orientation signal K_T w from the active torque low-passed,
/// T_T w' = u_active - w, in the proportional path (docs/senses.md):
/// \f[ u_{active} = -K_p (\sum_c w_c (\ldots) + K_T w(t - \tau_T)) - K_d \sum_c w_c \dot s_c \f]

#include <array>
#include <string>

#include "sepdyn/control/controller.hpp"
#include "sepdyn/control/sensor_noise.hpp"
#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

enum class Channel { Vestibular, Proprioceptive, Visual };
inline constexpr int kChannels = 3;
const char* to_string(Channel channel);

struct ChannelSpec {
  double weight = 0.0;
  double delay = 0.0;  ///< s
  NoiseSpec noise;     ///< psd 0: none
};

struct SensorySpec {
  std::string actuator;
  std::string body;  ///< the body whose tilt is sensed (default: the actuator's)
  double kp = 0.0, kd = 0.0;
  double upright = 0.0;  ///< the body's angle when upright (s*), rad
  std::array<ChannelSpec, kChannels> channels;
  MotionProfile scene = MotionProfile::constant(0.0);  ///< the visual scene's angle, rad
  std::string passive_coordinate;                      ///< empty: no passive term
  double stiffness = 0.0, damping = 0.0;
  /// Peterka's slow torque feedback K_T / (T_T s + 1): the active torque, low-passed with the
  /// time constant T_T (s), times K_T (rad/(N m)) joins the sensed tilt (read `delay` ago).
  /// K_T = 0: none.
  struct TorqueFeedback {
    double gain = 0.0, time_constant = 0.0, delay = 0.0;
  } torque_feedback;
};

/// A named deficit, applied to a spec's channels (docs/senses.md gives the numbers):
/// vestibular-loss, eyes-closed, neuropathy, slowed-reflexes. Throws InputError naming
/// `field` for another name.
void apply_deficit(const std::string& name, SensorySpec& spec, const std::string& field);

class SensoryFeedback final : public Controller {
 public:
  /// Noise tables span [start, end] (the run). Throws InputError naming the field for unknown
  /// names, negative gains or delays, or a body whose angle is not a sum of coordinates.
  SensoryFeedback(const Model& model, SensorySpec spec, double start, double end);
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override { return "sensory feedback"; }
  std::vector<double> delays() const override;
  std::vector<double> breakpoints() const override;
  const SensorySpec& spec() const { return spec_; }
  // the torque feedback's filter, when K_T != 0
  int num_states() const override { return spec_.torque_feedback.gain != 0.0 ? 1 : 0; }
  std::vector<std::pair<std::string, std::string>> state_columns() const override;
  void state_rates(const ControlInput& in, const double* signals, double* rates) const override;

 private:
  /// -K_p (error + K_T w) - K_d rate: the delayed, weighted senses' PD without the passive term.
  double active_torque(const ControlInput& in) const;
  // a body's angle in S is linear in q (planar chains): angle = gradient . q + offset
  struct AngleMap {
    VectorN gradient;
    double offset = 0.0;
  };
  SensorySpec spec_;
  int actuator_ = 0, passive_ = -1;
  AngleMap body_, base_;
  std::array<SensorNoise, kChannels> noise_;
};

}  // namespace sepdyn
