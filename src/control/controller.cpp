#include "sepdyn/control/controller.hpp"

#include "sepdyn/common/error.hpp"

namespace sepdyn {

void ZeroController::compute(const ControlInput& in, VectorU& u) const {
  u.setZero(in.model.num_actuators());
}

LinearFeedback::LinearFeedback(const Model& model,
                               Eigen::MatrixXd kp,
                               Eigen::MatrixXd kd,
                               Eigen::VectorXd reference,
                               Eigen::VectorXd offset)
    : kp_(std::move(kp)),
      kd_(std::move(kd)),
      reference_(std::move(reference)),
      offset_(std::move(offset)) {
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
        gains_.push_back({static_cast<int>(i), static_cast<int>(j), kp_(i, j), kd_(i, j)});
      }
    }
  }
}

void LinearFeedback::compute(const ControlInput& in, VectorU& u) const {
  // the non-zero gains only: a hip controller leaves the root and base columns empty
  u = offset_;
  for (const Gain& g : gains_) {
    u[g.actuator] -= g.kp * (in.data.q[g.coordinate] - reference_[g.coordinate]) +
                     g.kd * in.data.qd[g.coordinate];
  }
}

}  // namespace sepdyn
