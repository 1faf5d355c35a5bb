#pragma once
/// \file
/// A diving board's first bending mode as a tip body on a spring (docs/diving.md): a uniform
/// cantilever of length l, bending stiffness E I and mass m_beam, loaded at its tip, has
///   k = 3 E I / l^3,  m_b = (33 / 140) m_beam (Rayleigh's estimate of the mass moving with the
///   tip),
/// and its tip turns with the deflection d by the slope 3 d / (2 l).

#include <optional>
#include <string>

namespace sepdyn {

struct SpringboardSpec {
  double length = 4.8;   ///< l, m, > 0: from the fulcrum to the tip
  double modulus = 0.0;  ///< E, Pa, > 0
  /// The section: I (m^4) and the board's mass (kg) given, or a solid rectangle of `width` and
  /// `thickness` (m) of `density` (kg/m^3).
  std::optional<double> second_moment, mass;
  std::optional<double> width, thickness, density;
  double damping_ratio = 0.0;  ///< of critical, for the tip's equivalent mass
};

struct SpringboardEquivalent {
  double stiffness;      ///< k, N/m
  double mass;           ///< m_b, kg
  double damping;        ///< 2 zeta sqrt(k m_b), N s/m
  double tip_slope;      ///< rad per metre of tip deflection, 3 / (2 l)
  double second_moment;  ///< I, m^4
  double board_mass;     ///< m_beam, kg
};

/// Throws InputError naming `field`.<name> for a missing or out-of-range value.
SpringboardEquivalent springboard_equivalent(const SpringboardSpec& spec, const std::string& field);

}  // namespace sepdyn
