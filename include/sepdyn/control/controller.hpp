#pragma once
/// \file
/// Controllers of the body's actuators: u = f(t, sensed signals).

#include <memory>
#include <string>
#include <vector>

#include "sepdyn/control/delayed_coordinates.hpp"
#include "sepdyn/dynamics/data.hpp"
#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

/// What a controller may sense: time and the system's kinematics (q, qd and every body's pose in
/// data, after forward_kinematics), and the coordinates' past for delayed feedback.
struct ControlInput {
  double time = 0.0;
  const Model& model;
  const Data& data;
  /// The coordinates at earlier times; null where past and present agree (an equilibrium
  /// search): a delayed controller then reads the present.
  const DelayedCoordinates* past = nullptr;
  /// The controller's own states at `time` (Controller::num_states() of them), or null.
  const double* states = nullptr;
  /// Where they start among the system's controller states (past->states_at gives them all):
  /// non-zero for a part of a SumController.
  int state_offset = 0;
};

/// A signal only the contact solve gives, which a controller's states may follow (a sense of
/// force is a filter of it): a contact's normal or shear force, N, or a foot's centre of
/// pressure along the surface, m (System::feet; NaN while the foot is unloaded).
struct SolvedSignal {
  enum class Kind { Normal, Shear, CentreOfPressure };
  Kind kind = Kind::Normal;
  int index = 0;  ///< the contact (Normal, Shear) or the foot's body (CentreOfPressure)
};

/// A controller of the model's actuators. Implementations must not allocate in compute().
class Controller {
 public:
  virtual ~Controller() = default;
  /// Writes the actuator inputs (dim model.num_actuators()) into u.
  virtual void compute(const ControlInput& in, VectorU& u) const = 0;
  /// One-line description for logs and summaries.
  virtual std::string describe() const = 0;
  /// The delays (s, > 0) of the signals it reads, each once: a run steps over the
  /// discontinuities they carry forward and keeps its steps shorter than the shortest.
  virtual std::vector<double> delays() const { return {}; }
  /// The times (s) where an input of time it reads starts or stops moving (MotionProfile::
  /// breakpoints of its plans or its visual scene, each as the run sees it): a run lands on each.
  virtual std::vector<double> breakpoints() const { return {}; }

  // A controller may integrate states of its own with the motion (a sensor's filter, a slow
  // torque feedback), so that a delayed controller reads their past from the solution's
  // history like the coordinates'.
  /// How many; they follow the servo integrals in the system's state.
  virtual int num_states() const { return 0; }
  /// Their timeseries columns: (name, unit) each.
  virtual std::vector<std::pair<std::string, std::string>> state_columns() const { return {}; }
  /// The solved signals they follow, in the order state_rates() receives their values.
  virtual std::vector<SolvedSignal> solved_signals() const { return {}; }
  /// Their rates at the input compute() saw (in.states the present states), with the values
  /// the contact solve then gave the solved signals. Allocation-free.
  virtual void state_rates(const ControlInput& /*in*/,
                           const double* /*signals*/,
                           double* /*rates*/) const {}
  /// Their values at the start from the input and signals there (default: all 0; a sense of
  /// force starts settled on its signal).
  virtual void initial_states(const ControlInput& /*in*/,
                              const double* /*signals*/,
                              double* states) const {
    for (int i = 0; i < num_states(); ++i) states[i] = 0.0;
  }
};

/// No input: every actuator at zero.
class ZeroController final : public Controller {
 public:
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override { return "none"; }
};

/// Linear state feedback on the coordinates, optionally delayed by tau (>= 0):
/// \f[ u(t) = u_0 - K_p (q(t-\tau) - q^*) - K_d \dot q(t-\tau) \f]
/// where q* may move with time (plan()).
/// with K_p, K_d of size (num_actuators x num_coordinates). The paper's laws are of this form:
/// the hip PD on absolute angles of case 1 (u12 = -(400 th1 + 40 th1d), u13 = +(...)) and the
/// co-activation U = -K E'(Theta - Theta*) - L E' Thetadot, i.e. K_p = K E', K_d = L E'.
class LinearFeedback final : public Controller {
 public:
  /// Throws InputError if the sizes do not match the model.
  LinearFeedback(const Model& model,
                 Eigen::MatrixXd kp,
                 Eigen::MatrixXd kd,
                 Eigen::VectorXd reference,
                 Eigen::VectorXd offset,
                 double delay = 0.0);
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override;
  std::vector<double> delays() const override;
  std::vector<double> breakpoints() const override;
  double delay() const { return delay_; }
  const Eigen::MatrixXd& kp() const { return kp_; }
  const Eigen::MatrixXd& kd() const { return kd_; }
  const Eigen::VectorXd& reference() const { return reference_; }
  /// Moves coordinate k's reference along `plan` (its value q*(t), and its rate in place of 0
  /// in the damping term): u = u_0 - K_p (q(t-tau) - q*(t)) - K_d (qd(t-tau) - qd*(t)). A
  /// planned motion, such as a diver's crouch and extension, tracked by the joints' PD. The
  /// plan is the controller's own, so it is read at t, not delayed. Throws InputError for a
  /// coordinate out of range.
  void plan(int k, MotionProfile plan);

  /// A sense of a force or a centre of pressure, in the same delayed law:
  /// u[actuator] -= gain (w(t - tau) - reference), where w follows the signal through a
  /// receptor's first-order lag, T w' = signal - w, and starts settled on it (a centre of
  /// pressure while its foot is unloaded holds w). Its past comes from the solution's history.
  struct Sense {
    int actuator = 0;
    SolvedSignal signal;
    std::string name;  ///< the signal's column (heel.normal, foot.cop): w's is name + ".sensed"
    std::string unit;  ///< N or m
    double gain = 0.0, reference = 0.0;
    double time_constant = 0.005;  ///< T, s
  };
  /// Throws InputError naming `field` for an actuator out of range or a non-finite gain,
  /// reference, or a time constant that is not > 0.
  void add_sense(Sense sense, const std::string& field);
  int num_states() const override { return static_cast<int>(senses_.size()); }
  std::vector<std::pair<std::string, std::string>> state_columns() const override;
  std::vector<SolvedSignal> solved_signals() const override;
  void state_rates(const ControlInput& in, const double* signals, double* rates) const override;
  void initial_states(const ControlInput& in, const double* signals, double* states) const override;

 private:
  std::vector<Sense> senses_;
  Eigen::MatrixXd kp_, kd_;
  Eigen::VectorXd reference_, offset_;
  double delay_ = 0.0;
  std::vector<std::pair<int, MotionProfile>> plans_;  // (coordinate, its reference's motion)
  struct Gain {
    int actuator, coordinate;
    double kp, kd;
    int plan = -1;  // its coordinate's entry in plans_, or -1: the constant reference
  };
  std::vector<Gain> gains_;  // the non-zero entries of kp and kd, coordinate by coordinate
};

}  // namespace sepdyn
