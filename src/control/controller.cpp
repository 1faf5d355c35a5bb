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
}

void LinearFeedback::compute(const ControlInput& in, VectorU& u) const {
  // lazy products: a few actuators by a few coordinates, where a general kernel's set-up
  // dominates
  u = offset_;
  u.noalias() -= kp_.lazyProduct(in.data.q - reference_);
  u.noalias() -= kd_.lazyProduct(in.data.qd);
}

}  // namespace sepdyn
