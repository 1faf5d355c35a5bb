#include "sepdyn/model/skateboard.hpp"

#include <cmath>
#include <numbers>

#include "sepdyn/common/error.hpp"

namespace sepdyn {

void check_skateboard(const SkateboardParameters& p, const std::string& field) {
  const auto check = [&](const char* name, double v, bool ok, const char* rule) {
    check_input(std::isfinite(v) && ok, field + "." + name, v, rule);
  };
  check("rider_mass", p.rider_mass, p.rider_mass > 0.0, "must be > 0 (kg)");
  check("rider_com_height", p.rider_com_height, p.rider_com_height > 0.0, "must be > 0 (m)");
  check("rider_inertia", p.rider_inertia, p.rider_inertia >= 0.0, "must be >= 0 (kg m^2)");
  check("board_mass", p.board_mass, p.board_mass >= 0.0, "must be >= 0 (kg)");
  check("board_inertia", p.board_inertia, p.board_inertia >= 0.0, "must be >= 0 (kg m^2)");
  check("deck_height", p.deck_height, p.deck_height >= 0.0, "must be >= 0 (m)");
  check("truck_stiffness", p.truck_stiffness, p.truck_stiffness >= 0.0,
        "must be >= 0 (N m/rad): the trucks' torsional stiffness");
  check("truck_damping", p.truck_damping, p.truck_damping >= 0.0, "must be >= 0 (N m s/rad)");
  check("pivot_angle", p.pivot_angle, p.pivot_angle > 0.0 && p.pivot_angle < std::numbers::pi / 2,
        "must be in (0, pi/2) rad: the truck's pivot axis from the deck");
  check("wheelbase", p.wheelbase, p.wheelbase > 0.0, "must be > 0 (m)");
  check("speed", p.speed, true, "must be finite (m/s)");
  check("g", p.gravity, p.gravity >= 0.0, "must be >= 0 (m/s^2)");
}

void add_skateboard_frontal(ModelBuilder& b, const SkateboardParameters& p) {
  // the rigid rider lumped with the board: one body about the roll axis
  const double m = p.rider_mass + p.board_mass;
  const double h = (p.rider_mass * p.rider_com_height + p.board_mass * p.deck_height) / m;
  const double inertia = p.rider_inertia + p.board_inertia +
                         p.rider_mass * std::pow(p.rider_com_height - h, 2) +
                         p.board_mass * std::pow(p.deck_height - h, 2);
  b.add_body({.name = "board", .mass = m, .inertia = inertia, .com = {0.0, h}});
  b.add_revolute(b.base_name(), "board", {0.0, 0.0}, {0.0, 0.0}, "roll");
  BaseCoordinateSpec trucks;
  trucks.mode = BaseMode::Dynamic;
  trucks.stiffness = p.truck_stiffness;
  trucks.damping = p.truck_damping;
  b.drive_coordinate("roll", trucks);
  b.add_point("truck_axis", "board", {0.0, 0.0});
  b.add_point("deck_left", "board", {-0.1, p.deck_height});
  b.add_point("deck_right", "board", {0.1, p.deck_height});
  b.add_point("head", "board", {0.0, p.rider_com_height + 0.7});
  // a positive roll leans to -x, and the board turns towards the lean
  b.set_turning_frame("roll", p.speed, -2.0 * std::tan(p.pivot_angle) / p.wheelbase);
  b.set_gravity(p.gravity);
}

}  // namespace sepdyn
