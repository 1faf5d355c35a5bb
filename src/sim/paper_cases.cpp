#include "sepdyn/sim/paper_cases.hpp"

#include <cmath>
#include <numbers>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

std::unique_ptr<Controller> paper_hip_pd(const Model& model,
                                         double kp,
                                         double kd,
                                         const std::string& prefix) {
  const int n = model.num_coordinates(), nu = model.num_actuators();
  const int th1 = model.coordinate_index(prefix + "th1");
  const int u12 = model.actuator_index(prefix + "u12"), u13 = model.actuator_index(prefix + "u13");
  Eigen::MatrixXd Kp = Eigen::MatrixXd::Zero(nu, n), Kd = Eigen::MatrixXd::Zero(nu, n);
  // u12 = -(kp th1 + kd th1d), u13 = +(kp th1 + kd th1d): net torso torque -2 (kp th1 + kd th1d)
  Kp(u12, th1) = kp;
  Kd(u12, th1) = kd;
  Kp(u13, th1) = -kp;
  Kd(u13, th1) = -kd;
  return std::make_unique<LinearFeedback>(model, Kp, Kd, Eigen::VectorXd::Zero(n),
                                          Eigen::VectorXd::Zero(nu));
}

Scenario paper_double_support_case(int number, const PaperBipedParameters& p) {
  check_input(number == 1 || number == 2, "case", number,
              "double support cases are 1 (betad = 1) and 2 (betad = sin(pi t))");
  Scenario s;
  s.name = "paper-case" + std::to_string(number);
  s.description = number == 1 ? "paper case 1: double support, betad = 1 rad/s"
                              : "paper case 2: double support, betad = sin(pi t)";
  Model model =
      paper_biped(p, number == 1 ? paper_spin_constant_rate(1.0) : paper_spin_sine_rate());
  const double half_stance = std::sin(std::numbers::pi / 4.0);
  auto controller = paper_hip_pd(model);
  s.q0 = paper_double_support_pose(p, half_stance);
  s.qd0 = Eigen::VectorXd::Zero(model.num_coordinates());
  s.system = std::make_unique<System>(std::move(model), paper_double_support(half_stance),
                                      std::move(controller));
  s.simulation.end_time = 10.0;
  s.simulation.output_interval = 0.01;
  return s;
}

}  // namespace sepdyn
