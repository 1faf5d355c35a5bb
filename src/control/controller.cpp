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
  // plain loops: a few actuators by a few coordinates, where a general kernel's set-up
  // dominates; column by column (the gains are column-major)
  u = offset_;
  for (Eigen::Index j = 0; j < kp_.cols(); ++j) {
    const double e = in.data.q[j] - reference_[j], v = in.data.qd[j];
    for (Eigen::Index i = 0; i < kp_.rows(); ++i) u[i] -= kp_(i, j) * e + kd_(i, j) * v;
  }
}

}  // namespace sepdyn
