#pragma once
/// \file
/// A standing person from height and mass, with segments from Winter's anthropometric table
/// (D. A. Winter, "Biomechanics and Motor Control of Human Movement", 4th ed., 2009, Table 4.1,
/// after Dempster): each segment's mass as a fraction of the body's, its length as a fraction
/// of the height, its centre of mass and radius of gyration as fractions of its length
/// (docs/human.md).
///
/// `human-sagittal` is the sagittal plane with both legs lumped into one (they move together
/// when standing): foot, shank, thigh and head-arms-trunk (HAT), joined at the ankle, knee and
/// hip. The foot stands on the base on a heel and a toe contact; the knee has a stop at full
/// extension (a unilateral joint limit). Every joint angle is relative to the segment below,
/// counter-clockwise for a person facing +x: ankle > 0 leans the shank back, knee > 0 flexes
/// the knee, hip > 0 leans the trunk back.

#include <string>
#include <vector>

#include "sepdyn/contact/contact.hpp"
#include "sepdyn/model/model.hpp"

namespace sepdyn {

struct HumanParameters {
  double height = 1.8;  ///< m, in [1.0, 2.2]
  double mass = 75.0;   ///< kg, in [20, 200]
  double gravity = 9.81;
  double friction = 1.0;        ///< the soles' mu_s = mu_k on the base
  double knee_limit = 0.0;      ///< the knee's stop: the least knee angle, rad (0: straight)
  bool joint_actuators = true;  ///< ankle_torque, knee_torque, hip_torque
};

/// One segment, in SI units.
struct Segment {
  double mass = 0.0, length = 0.0;
  double com_from_distal = 0.0;  ///< m from the joint below
  double inertia = 0.0;          ///< about its centre of mass, kg m^2
};

/// The lumped sagittal segments and foot geometry for `p` (InputError naming
/// `field`.height / .mass outside the table's range).
struct SagittalBody {
  Segment foot, shank, thigh, hat;     ///< legs lumped: both feet, shanks, thighs
  double ankle_height = 0.0;           ///< the ankle above the sole, m
  double heel = 0.0, toe = 0.0;        ///< the sole's ends behind / ahead of the ankle, m
  Vector2 foot_com = Vector2::Zero();  ///< in the foot frame (origin on the sole below the ankle)
  double head_above_hip = 0.0;
};
SagittalBody human_sagittal_segments(const HumanParameters& p,
                                     const std::string& field = "parameters");

/// Adds the sagittal model: bodies foot, shank, thigh, hat; the foot floating on the base
/// (coordinates foot_x, foot_y, foot_angle: the point below the ankle and the sole's angle);
/// coordinates ankle, knee, hip; points heel, toe, ankle, knee, hip, head, knee_stop; actuators
/// per HumanParameters. Every name prefixed.
void add_human_sagittal(ModelBuilder& b, const HumanParameters& p, const std::string& prefix = "");
/// Its contacts: heel and toe on the base at the standing pose (foot at the origin), and the
/// knee's stop (frictionless, between the thigh and the shank), separated.
std::vector<ContactSpec> human_sagittal_contacts(const HumanParameters& p,
                                                 const std::string& prefix = "");

/// `human-frontal`: the frontal plane, facing the viewer (+x is the person's left): the
/// head-arms-trunk with the pelvis, two legs (thigh and shank as one segment: the knees are
/// straight in this plane), two feet. The trunk floats (trunk_x, trunk_y, trunk_angle: the
/// trunk's point on the ground between the feet when standing, so standing is all zeros); hips
/// (left_hip, right_hip: ab- and adduction, each leg relative to the trunk) and ankles (left_ankle,
/// right_ankle: inversion and eversion, each foot relative to its leg), counter-clockwise. Each
/// foot stands on its lateral and medial edge. Hip joints 0.05 H either side of the midline, feet
/// 0.055 H wide (docs/human.md).
void add_human_frontal(ModelBuilder& b, const HumanParameters& p, const std::string& prefix = "");
/// Its contacts: each foot's edges on the base, the legs vertical under the hips.
std::vector<ContactSpec> human_frontal_contacts(const HumanParameters& p,
                                                const std::string& prefix = "");
/// The trunk's height above the base (trunk_y) when the legs are vertical and the feet flat.
double human_frontal_standing_height(const HumanParameters& p);

}  // namespace sepdyn
