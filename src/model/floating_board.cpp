#include "sepdyn/model/floating_board.hpp"

#include <cmath>
#include <numbers>

#include "sepdyn/common/check_positive.hpp"
#include "sepdyn/common/error.hpp"

namespace sepdyn {

void check_float(const FloatSpec& s, const std::string& field) {
  check_positive(field + ".length", s.length, "m");
  check_positive(field + ".beam", s.beam, "m");
  check_positive(field + ".density", s.density, "kg/m^3");
  const auto non_negative = [&field](const char* name, const std::optional<double>& v,
                                     const char* unit) {
    if (v)
      check_input(std::isfinite(*v) && *v >= 0.0, field + "." + name, *v,
                  std::string("must be finite and >= 0 (") + unit + ")");
  };
  non_negative("added_mass", s.added_mass, "kg");
  non_negative("added_inertia", s.added_inertia, "kg m^2");
  non_negative("heave_damping", s.heave_damping, "N s/m");
  non_negative("pitch_damping", s.pitch_damping, "N m s/rad");
  non_negative("carries", s.carries, "kg");
  check_input(std::isfinite(s.damping_ratio) && s.damping_ratio >= 0.0, field + ".damping_ratio",
              s.damping_ratio, "must be finite and >= 0 (a fraction of critical)");
}

FloatCoefficients float_coefficients(const FloatSpec& s, double g, double m) {
  FloatCoefficients c{};
  const double L = s.length, B = s.beam;
  c.heave_stiffness = s.density * g * L * B;
  c.pitch_stiffness = s.density * g * B * L * L * L / 12.0;
  // strip theory, low frequency: a flat plate at the surface adds half the mass of the water
  // in a circle of diameter B per unit length, rho pi B^2 / 8
  c.added_mass = s.added_mass.value_or(s.density * std::numbers::pi * B * B * L / 8.0);
  c.added_inertia = s.added_inertia.value_or(c.added_mass * L * L / 12.0);
  c.heave_damping = s.heave_damping.value_or(2.0 * s.damping_ratio *
                                             std::sqrt(c.heave_stiffness * (m + c.added_mass)));
  c.pitch_damping = s.pitch_damping.value_or(
      2.0 * s.damping_ratio * std::sqrt(c.pitch_stiffness * (m * L * L / 12.0 + c.added_inertia)));
  c.buoyancy = m * g;
  return c;
}

void add_float(ModelBuilder& b, const FloatSpec& s) {
  const FloatCoefficients c =
      float_coefficients(s, b.gravity(), s.carries.value_or(b.total_mass()));
  BaseCoordinateSpec heave;
  heave.mode = BaseMode::Dynamic;
  heave.profile = s.elevation;
  heave.inertia = c.added_mass;
  heave.servo = {.gain = 1.0, .kp = c.heave_stiffness, .ki = 0.0, .kd = c.heave_damping};
  heave.load = c.buoyancy;
  heave.push_only = true;  // the water lets a board that leaves it go
  b.drive_coordinate(s.heave, heave);
  BaseCoordinateSpec pitch;
  pitch.mode = BaseMode::Dynamic;
  pitch.profile = s.slope;
  pitch.inertia = c.added_inertia;
  pitch.servo = {.gain = 1.0, .kp = c.pitch_stiffness, .ki = 0.0, .kd = c.pitch_damping};
  b.drive_coordinate(s.pitch, pitch);
}

}  // namespace sepdyn
