#pragma once
/// \file
/// Stance-ankle PD referenced to the gravito-inertial vertical at the body's centre of mass
/// (the reference's cases 3-4):
/// \f[ \tau_a = -K_a\,(\theta - (\theta_{up} - \varphi)) - L_a\,\dot\theta,\qquad
///     \varphi = \operatorname{atan2}(\dot\beta^2 (r + x_{com}),\ g) \f]
/// where theta is the stance leg's coordinate, theta_up its value when the leg points along the
/// plain vertical (pi for the paper's legs), and phi the tilt of gravity plus centrifugal
/// acceleration at the centre of mass. Without a spinning base, or with `gravito_inertial` off,
/// phi = 0 and this is a plain PD about the vertical.

#include "sepdyn/control/controller.hpp"

namespace sepdyn {

class GravitoInertialAnklePd final : public Controller {
 public:
  /// Throws InputError naming the actuator or coordinate if unknown, or for negative gains.
  GravitoInertialAnklePd(const Model& model,
                         const std::string& actuator,
                         const std::string& coordinate,
                         double kp,
                         double kd,
                         double upright,
                         bool gravito_inertial = true);
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override { return "gravito-inertial ankle PD"; }
  /// phi for the current kinematics in `data`, rad.
  static double gravito_inertial_tilt(const Model& model, const Data& data);

 private:
  int actuator_, coordinate_;
  double kp_, kd_, upright_;
  bool gravito_inertial_;
};

/// The sum of several controllers' inputs.
class SumController final : public Controller {
 public:
  explicit SumController(std::vector<std::unique_ptr<Controller>> parts);
  void compute(const ControlInput& in, VectorU& u) const override;
  std::string describe() const override;
  std::vector<double> delays() const override;
  std::vector<double> breakpoints() const override;
  // the parts' states, one after another
  int num_states() const override;
  std::vector<std::pair<std::string, std::string>> state_columns() const override;
  std::vector<SolvedSignal> solved_signals() const override;
  void state_rates(const ControlInput& in, const double* signals, double* rates) const override;
  void initial_states(const ControlInput& in, const double* signals, double* states) const override;

 private:
  /// Part i's input: its states' pointer and offset.
  ControlInput part_input(const ControlInput& in, std::size_t i) const;
  std::vector<std::unique_ptr<Controller>> parts_;
  std::vector<int> state_start_, signal_start_;  // per part, and the total at the end
};

}  // namespace sepdyn
