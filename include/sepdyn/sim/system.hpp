#pragma once
/// \file
/// The simulated system: a model, its contacts, a controller, and the base's servos, seen as the
/// first-order ODE x' = f(t, x) that the integrators solve.
///
/// State layout: x = [q_d, qd_d, z] where q_d are the dynamic coordinates (the body's and any
/// dynamic base coordinate, in model order) and z the error integrals of the base servos (one
/// per dynamic base coordinate with a servo). Prescribed base coordinates are not in x: they
/// come from their profiles at time t.

#include <memory>
#include <vector>

#include "sepdyn/contact/constrained_dynamics.hpp"
#include "sepdyn/control/controller.hpp"

namespace sepdyn {

/// Settings of the system's evaluation.
struct SystemOptions {
  /// Baumgarte rate alpha (1/s) of the constraint drift stabilisation; 0 disables it.
  double baumgarte = 10.0;
};

/// Scratch space of one evaluation; one per thread.
struct Workspace {
  explicit Workspace(const Model& model, std::size_t num_contacts);
  Data data;
  ConstrainedData constrained;
  VectorN q, qd, qdd_prescribed, tau;
  VectorU u;
  SolveStatus status = SolveStatus::Ok;
};

class System {
 public:
  /// Takes ownership of the controller (nullptr: no control). Throws InputError for bad contacts.
  System(Model model,
         std::vector<ContactSpec> contacts,
         std::unique_ptr<Controller> controller,
         SystemOptions options = {});

  const Model& model() const { return model_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<ContactMode>& modes() const { return modes_; }
  const Controller& controller() const { return *controller_; }
  const SystemOptions& options() const { return options_; }
  /// Indices in q of the integrated (dynamic) coordinates.
  const std::vector<int>& dynamic_coordinates() const { return dynamic_; }
  int num_servo_states() const { return static_cast<int>(servos_.size()); }
  int state_size() const { return 2 * static_cast<int>(dynamic_.size()) + num_servo_states(); }

  /// State vector from full coordinates and rates (prescribed entries are ignored; servo
  /// integrals start at 0).
  Eigen::VectorXd make_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  /// Full q, qd (prescribed coordinates from their profiles) and the prescribed accelerations.
  void expand(double t, const double* x, Workspace& ws) const;

  /// x' = f(t, x). Returns false if the evaluation failed (status in ws.status) or produced a
  /// non-finite value. Allocation-free.
  bool derivative(double t, const double* x, double* xdot, Workspace& ws) const;

 private:
  struct Servo {
    int coordinate;  // index in q
    int state;       // index of its integral in x
    const BaseCoordinate* base;
  };
  Model model_;
  std::vector<Contact> contacts_;
  std::vector<ContactMode> modes_;
  std::unique_ptr<Controller> controller_;
  SystemOptions options_;
  std::vector<int> dynamic_;
  std::vector<const BaseCoordinate*> prescribed_;
  std::vector<Servo> servos_;
};

}  // namespace sepdyn
