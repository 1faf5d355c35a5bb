#pragma once
/// \file
/// Controllers of the body's actuators: u = f(t, sensed signals).

#include <memory>
#include <string>
#include <vector>

#include "sepdyn/dynamics/data.hpp"

namespace sepdyn {

/// What a controller may sense: time and the system's kinematics (q, qd and every body's pose in
/// data, after forward_kinematics).
struct ControlInput {
  double time = 0.0;
  const Model& model;
  const Data& data;
};

/// A controller of the model's actuators. Implementations must not allocate in compute().
class Controller {
 public:
  virtual ~Controller() = default;
  /// Writes the actuator inputs (dim model.num_actuators()) into u.
  virtual void compute(const ControlInput& in, VectorU& u) const = 0;
  /// One-line description for logs and summaries.
  virtual std::string describe() const = 0;
};

/// No input: every actuator at zero.
class ZeroController final : public Controller {
 public:
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override { return "none"; }
};

/// Linear state feedback on the coordinates:
/// \f[ u = u_0 - K_p (q - q^*) - K_d \dot q \f]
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
                 Eigen::VectorXd offset);
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override { return "linear state feedback"; }
  const Eigen::MatrixXd& kp() const { return kp_; }
  const Eigen::MatrixXd& kd() const { return kd_; }
  const Eigen::VectorXd& reference() const { return reference_; }

 private:
  Eigen::MatrixXd kp_, kd_;
  Eigen::VectorXd reference_, offset_;
  struct Gain {
    int actuator, coordinate;
    double kp, kd;
  };
  std::vector<Gain> gains_;  // the non-zero entries of kp and kd, coordinate by coordinate
};

}  // namespace sepdyn
