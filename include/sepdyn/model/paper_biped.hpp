#pragma once
/// \file
/// The paper's biped on a rotating platform (docs/paper-biped.md), built through the
/// generic ModelBuilder.
///
/// q = [x, y, th1, th2, th3, beta]: (x, y) the torso's centre of mass in the platform frame
/// (x radially outward, y up), th_i the absolute angle of link i from +y towards +x (clockwise),
/// beta the platform's spin about the vertical axis x = -r. Link 1 is the torso, 2 the right
/// (outer) leg, 3 the left (inner) leg; all meet at the hip = (x - k1 sin th1, y - k1 cos th1).

#include <string>
#include <vector>

#include "sepdyn/contact/contact.hpp"
#include "sepdyn/model/model.hpp"

namespace sepdyn {

/// Parameters (SI) of the paper's biped; defaults are the paper's.
struct PaperBipedParameters {
  double r = 3.0;                          ///< distance of the spin axis, m
  double l2 = 1.0, l3 = 1.0;               ///< leg lengths (hip to foot), m
  double k1 = 0.28;                        ///< hip to torso centre of mass, m
  double k2 = 0.46, k3 = 0.46;             ///< hip to leg centre of mass, m
  double I1 = 3.25, I2 = 1.4, I3 = 1.4;    ///< inertias about the centres of mass, kg m^2
  double m1 = 50.0, m2 = 12.0, m3 = 12.0;  ///< masses, kg
  double g = 10.0;                         ///< m/s^2
  /// Add stance-ankle actuators ankle2, ankle3 (torque of the platform on the leg) after the three
  /// hip actuators u12, u13, u23.
  bool ankle_actuators = false;
};

/// The names the paper's controllers act on: what a scenario's co-activation and ankle PD take
/// when they name none (the built-in supplies them, so that generic code names nothing of the
/// biped's).
struct PaperBipedControlNames {
  std::vector<std::string> hip_actuators{"u12", "u13", "u23"};
  std::vector<std::string> link_angles{"th1", "th2", "th3"};
  std::string stance_ankle = "ankle2";  ///< the right foot's ankle, when ankle_actuators is set
  std::string stance_leg = "th2";
};

/// The platform's spin as in case 1: prescribed, betad = 1 rad/s.
BaseCoordinateSpec paper_spin_constant_rate(double rate = 1.0);
/// The platform's spin as in case 2: prescribed, betad = sin(pi t), beta(0) = 0.
BaseCoordinateSpec paper_spin_sine_rate();

/// The biped's bodies, joints, points and actuators, with the spin radius r set and no base
/// coordinate yet: add them, then build().
ModelBuilder paper_biped_builder(const PaperBipedParameters& p = {});
/// Adds the biped's bodies, joints, points and actuators to `b`, every name prefixed (a second
/// rider: "rider2/" gives rider2/torso, rider2/th1, rider2/foot2, rider2/u12). Gravity and the
/// spin radius are the builder's.
void add_paper_biped(ModelBuilder& b,
                     const PaperBipedParameters& p,
                     const std::string& prefix = "");

/// The biped with the given spin coordinate. Actuators u12, u13, u23 are the paper's internal
/// hip torques with generalized force E U, E = [[1,-1,0],[-1,0,1],[0,1,-1]] on (th1, th2, th3).
/// Points: hip, foot2, foot3, head (top of the torso, 2 k1 above its centre of mass).
Model paper_biped(const PaperBipedParameters& p = {},
                  const BaseCoordinateSpec& spin = paper_spin_constant_rate());

/// Contacts foot2 and foot3 pinned at x = +-half_stance on the platform surface y = 0.
std::vector<ContactSpec> paper_double_support(double half_stance);
/// Contact foot2 pinned at x = 0 (single support on the right foot).
std::vector<ContactSpec> paper_single_support();

/// Friction of the biped's body contacts (paper_biped_body_contacts).
struct BodyContactFriction {
  double platform = 1.0;  ///< hip and head against the platform
  double limbs = 0.3;     ///< a leg against the other leg or the torso
};

/// The contacts that keep the biped's links out of the platform and out of each other, all
/// separated at the start, for falls: the hip and the head against the platform (with the feet,
/// the ends of every link: a straight link first touches a plane with an end); foot2 against
/// either side of leg3 (the legs share the hip, so this is the legs meeting along their whole
/// length); the middle of each leg against either side of the torso (a leg swung up to the
/// torso). Named hip, head, legs_pos, legs_neg, mid2_torso_pos, ... (pos/neg: the side, +x or
/// -x of the surface link's frame).
std::vector<ContactSpec> paper_biped_body_contacts(const PaperBipedParameters& p = {},
                                                   const BodyContactFriction& friction = {},
                                                   const std::string& prefix = "");

/// Full coordinates (dim 6, beta = 0) of the biped standing with the hip above the platform
/// origin offset, feet at +-half_stance: th2 = pi - asin(half_stance / l2), th3 = pi + asin(...).
Eigen::VectorXd paper_double_support_pose(const PaperBipedParameters& p,
                                          double half_stance,
                                          double th1 = 0.0);

}  // namespace sepdyn
