#pragma once
/// \file
/// A board floating on the sea (a surfboard, a raft): the linear hydrostatics and
/// hydrodynamics of a thin rectangular waterplane, as drives of the board's heave and pitch
/// (docs/surf.md).
///
/// With y the height of the board's centre of floatation (on its static waterline) and theta
/// its pitch, under a sea of elevation eta(t) and slope s(t) at that point:
///   (M_y + a_z) y'' = ... + W + k_z (eta - y) + c_z (eta' - y'),  k_z = rho g L B
///   (I + a_t) theta'' = ... + k_t (s - theta) + c_t (s' - theta'),  k_t = rho g B L^3 / 12
/// where `...` is what the engine computes (gravity on every body, the rider's contact loads),
/// W = g times the carried mass is the buoyancy at rest, and the added mass and inertia default to
/// strip theory's low-frequency values for a flat plate at the surface, a_z = rho pi B^2 L / 8
/// and a_t = a_z L^2 / 12. eta and s are the sea as the plate feels it, the Froude-Krylov heave
/// force and pitch moment of each harmonic over the board's length (sea_under_plate); waves
/// much longer than the board give the surface's elevation and slope at the point.

#include <optional>
#include <string>

#include "sepdyn/model/model.hpp"
#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

struct FloatSpec {
  std::string heave, pitch;  ///< the root joint's y and angle coordinates
  double length = 2.0;       ///< L, m, > 0: the waterplane's length (along x)
  double beam = 0.5;         ///< B, m, > 0: its width (out of the plane)
  double density = 1025.0;   ///< rho, kg/m^3, > 0 (sea water)
  std::optional<double> added_mass, added_inertia;  ///< kg, kg m^2 (default: strip theory)
  /// The heave and pitch damping as a fraction of critical, for the carried mass (and, in pitch,
  /// that mass spread along the board, M L^2 / 12, with the added inertia).
  double damping_ratio = 0.2;
  std::optional<double> heave_damping, pitch_damping;  ///< N s/m, N m s/rad: given directly
  std::optional<double> carries;  ///< kg: the mass the water holds (default: the whole model)
  /// eta(t), m, and s(t), rad: the sea as the board feels it (sea_under_plate)
  MotionProfile elevation = MotionProfile::constant(0.0);
  MotionProfile slope = MotionProfile::constant(0.0);
};

/// The coefficients of FloatSpec's equations for a carried mass M (kg) under gravity g.
struct FloatCoefficients {
  double heave_stiffness, pitch_stiffness;  ///< k_z N/m, k_t N m/rad
  double added_mass, added_inertia;         ///< a_z kg, a_t kg m^2
  double heave_damping, pitch_damping;      ///< c_z N s/m, c_t N m s/rad
  double buoyancy;                          ///< W = M g, N
};

/// Throws InputError naming `field`.<name> for a value out of range.
void check_float(const FloatSpec& spec, const std::string& field);

FloatCoefficients float_coefficients(const FloatSpec& spec, double gravity, double carried_mass);

/// Drives the spec's heave and pitch coordinates (dynamic, with the added inertia and a servo of
/// gain 1 on the sea's elevation and slope), the carried mass defaulting to the builder's whole.
void add_float(ModelBuilder& builder, const FloatSpec& spec);

}  // namespace sepdyn
