#pragma once
/// \file
/// Minimal coordinates of a contact mode about a point q* of its constraint manifold.
///
/// The active contacts hold C(q) = 0. With N an orthonormal basis of the null space of the
/// constraint Jacobian at q* (over the dynamic coordinates) and Np one of its complement, a state
/// near q* is q = q* + N xi + Np eta, qd = N xid + Np etad with eta and etad solved so that the
/// contacts hold (Newton on C, then the linear rate condition). Then xi = N'(q - q*) and
/// xid = N' qd exactly: z = [xi, xid] are linear functions of the state, so V(z) = z' P z is a
/// function of the state and its time derivative is 2 z' P [N' qd, N' qdd] with no chart
/// correction.

#include <string>

#include <Eigen/Core>

#include "sepdyn/sim/scenario.hpp"

namespace sepdyn {

/// Whether a contact mode still holds at a state: every active contact presses (normal > 0) and
/// every stuck one stays inside its friction cone.
struct ModeCheck {
  bool holds = true;
  int contact = -1;      ///< the first contact that fails (-1: none)
  const char* why = "";  ///< "normal force <= 0" or "outside the friction cone"
};

class MinimalChart {
 public:
  /// The chart of the scenario's initial contact modes about q_star (every coordinate), with the
  /// base coordinates taken from their profiles at `time`.
  /// The controller's own states at the origin are w_star (empty: all 0).
  MinimalChart(const Scenario& scenario,
               const Eigen::VectorXd& q_star,
               double time,
               Eigen::VectorXd w_star = {});

  Eigen::Index size() const { return tangent_.cols(); }  ///< k: minimal coordinates
  const Eigen::MatrixXd& tangent() const { return tangent_; }
  const Eigen::VectorXd& origin() const { return q_star_; }
  double time() const { return time_; }
  const System& system() const { return system_; }

  /// The state (every coordinate and rate) at z = [xi, xid]. Returns false if the contacts
  /// cannot be made to hold there (Newton does not converge).
  bool state(const Eigen::VectorXd& z, Eigen::VectorXd& q, Eigen::VectorXd& qd) const;

  /// z of a state on the manifold.
  Eigen::VectorXd coordinates(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  /// The controller's own states (Controller::num_states), m: with them z may be
  /// [xi, xid, dw], 2k + m entries, dw their offset from w_star; with 2k they hold at w_star.
  Eigen::Index num_controller_states() const { return w_star_.size(); }
  const Eigen::VectorXd& controller_states() const { return w_star_; }
  /// The system's state at z (2k or 2k + m entries), or false (see state()).
  bool system_state(const Eigen::VectorXd& z, Eigen::VectorXd& x) const;

  /// zdot = [xid, N' qdd] at z (and the controller states' rates, for 2k + m entries), the
  /// mode's contact forces left in ws; ws.u_offset is added to the controller's inputs. Returns
  /// false if the state or the dynamics cannot be evaluated.
  bool derivative(const Eigen::VectorXd& z, Workspace& ws, Eigen::VectorXd& zdot) const;

  /// The mode check on the contact forces a derivative() call left in ws.
  ModeCheck check_mode(const Workspace& ws) const;

 private:
  const System& system_;
  Eigen::VectorXd q_star_, w_star_;
  double time_;
  Eigen::MatrixXd tangent_, normal_;  // N (nd x k) and Np (nd x m)
};

/// Throws SimulationError (exit 3: nothing to analyse) when a linearisation about a state would
/// have `dimension` 0: the stuck contacts hold every dynamic coordinate (a box flat on a belt on
/// two stuck corners) and the controller has no states of its own. `analysis` names the caller.
void require_free_motion(Eigen::Index dimension, const std::string& analysis, double time);

/// The active constraint rows' Jacobian over the dynamic coordinates at q.
Eigen::MatrixXd dynamic_constraint_jacobian(const System& system, const Eigen::VectorXd& q);

}  // namespace sepdyn
