#include "sepdyn/model/springboard.hpp"

#include <cmath>

#include "sepdyn/common/check_positive.hpp"
#include "sepdyn/common/error.hpp"

namespace sepdyn {

SpringboardEquivalent springboard_equivalent(const SpringboardSpec& s, const std::string& field) {
  check_positive(field + ".length", s.length, "m");
  check_positive(field + ".modulus", s.modulus, "Pa");
  check_input(std::isfinite(s.damping_ratio) && s.damping_ratio >= 0.0, field + ".damping_ratio",
              s.damping_ratio, "must be finite and >= 0 (a fraction of critical)");
  const bool given = s.second_moment || s.mass;
  const bool solid = s.width || s.thickness || s.density;
  check_input(
      given != solid, field + (given ? ".width" : ".second_moment"),
      given ? "given with second_moment or mass" : "missing",
      "give the section as {second_moment, mass} or as a solid {width, thickness, density}");
  SpringboardEquivalent e{};
  if (given) {
    check_input(s.second_moment && s.mass, field + (s.second_moment ? ".mass" : ".second_moment"),
                "missing", "give both second_moment (m^4) and mass (kg)");
    check_positive(field + ".second_moment", *s.second_moment, "m^4");
    check_positive(field + ".mass", *s.mass, "kg");
    e.second_moment = *s.second_moment;
    e.board_mass = *s.mass;
  } else {
    const auto present = [&field](const char* name, const std::optional<double>& v,
                                  const char* unit) {
      check_input(v.has_value(), field + "." + name, "missing",
                  "a solid section needs width, thickness and density");
      check_positive(field + "." + name, *v, unit);
    };
    present("width", s.width, "m");
    present("thickness", s.thickness, "m");
    present("density", s.density, "kg/m^3");
    e.second_moment = *s.width * std::pow(*s.thickness, 3) / 12.0;
    e.board_mass = *s.density * *s.width * *s.thickness * s.length;
  }
  e.stiffness = 3.0 * s.modulus * e.second_moment / std::pow(s.length, 3);
  e.mass = 33.0 / 140.0 * e.board_mass;
  e.damping = 2.0 * s.damping_ratio * std::sqrt(e.stiffness * e.mass);
  e.tip_slope = 1.5 / s.length;
  return e;
}

}  // namespace sepdyn
