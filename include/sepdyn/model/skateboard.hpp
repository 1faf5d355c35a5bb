#pragma once
/// \file
/// A skateboard and its rider in the frontal plane, after Hubbard's lateral dynamics
/// (M. Hubbard, "Lateral dynamics and stability of the skateboard", J. Appl. Mech. 46, 1979;
/// docs/skateboard.md). The board rolls by `roll` about its truck axis at ground level, against
/// the trucks' torsional stiffness k and damping c. The trucks steer with the roll: each turns by
/// roll tan(lambda), front and rear opposite ways, so the path's curvature is
/// 2 tan(lambda) roll / L for wheelbase L, towards the lean. At forward speed v the board's frame
/// turns at v times that curvature, and every body on it feels the turning frame's loads
/// (TurningFrame, model.hpp).
///
/// The plane: x across the board (the rider's right), y up; `roll` counter-clockwise, so a
/// positive roll leans the rider to -x. `rider: rigid`: the rider is one rigid body fixed to the
/// deck, lumped with the board into the body `board`.

#include "sepdyn/model/model.hpp"

namespace sepdyn {

struct SkateboardParameters {
  double rider_mass = 70.0;        ///< kg, > 0
  double rider_com_height = 1.0;   ///< the rider's centre of mass above the roll axis, m, > 0
  double rider_inertia = 10.0;     ///< about the rider's centre of mass, kg m^2, >= 0
  double board_mass = 0.0;         ///< kg, >= 0
  double board_inertia = 0.0;      ///< about the board's centre of mass, kg m^2, >= 0
  double deck_height = 0.1;        ///< the board's centre of mass above the roll axis, m, >= 0
  double truck_stiffness = 300.0;  ///< k, N m/rad, >= 0
  double truck_damping = 0.0;      ///< c, N m s/rad, >= 0
  double pivot_angle = 0.7853981633974483;  ///< lambda, rad, in (0, pi/2)
  double wheelbase = 0.45;                  ///< L, m, > 0
  double speed = 0.0;                       ///< v, m/s
  double gravity = 9.81;
};

/// Throws InputError naming `field`.<parameter> for a value out of its range.
void check_skateboard(const SkateboardParameters& p, const std::string& field = "parameters");

/// Adds the board with its rigid rider (body `board`, coordinate `roll`, driven as a torsional
/// spring and damper, points `truck_axis`, `deck_left`, `deck_right` and `head`) and the turning
/// frame.
void add_skateboard_frontal(ModelBuilder& b, const SkateboardParameters& p);

}  // namespace sepdyn
