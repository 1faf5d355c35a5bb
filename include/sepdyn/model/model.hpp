#pragma once
/// \file
/// The immutable description of a separable coupled system: a planar tree of rigid bodies (the
/// influenced subsystem, e.g. a person or a robot) carried by a base (the dominant subsystem, e.g.
/// a platform) whose coordinates are each prescribed or dynamic.
///
/// Built in two stages (after MuJoCo's mjSpec -> mjModel and Drake's Finalize()): describe the
/// system with a ModelBuilder, then `build()` validates everything once and returns a Model.
/// Nothing downstream re-validates. A Model holds no state.
///
/// Frames: the *plane frame* S is the vertical plane of motion, x horizontal, y up; gravity is -g
/// along y. When the base spins, S turns with it about the vertical axis x = -spin_radius. The
/// *base frame* B is the platform: origin (xb, yb) in S, tilted by phib (counter-clockwise). The
/// body's root coordinates and absolute angles are measured in B.

#include <optional>
#include <string>
#include <vector>

#include "sepdyn/common/types.hpp"
#include "sepdyn/model/motion_profile.hpp"

namespace sepdyn {

/// Sense in which an angle coordinate (or an actuator torque) is positive.
enum class AngleSense {
  CounterClockwise = 1,  ///< about +z (right-handed, x towards y)
  Clockwise = -1,        ///< about -z; the paper's convention (angle from +y towards +x)
};

/// What an angle coordinate is measured against.
enum class AngleReference {
  Absolute,  ///< the body's angle in the base frame (the paper's segment angles)
  Relative,  ///< the joint angle: the body's angle relative to its parent
};

/// A rigid body of the influenced subsystem.
struct BodySpec {
  std::string name;      ///< unique name
  double mass = 0.0;     ///< kg, >= 0
  double inertia = 0.0;  ///< kg m^2 about the centre of mass, axis normal to the plane
  /// kg m^2 about the vertical axis through the centre of mass, used only by a spinning base.
  /// Taken independent of the body's orientation (inertia isotropic in the plane). Defaults to
  /// `inertia` when not set.
  std::optional<double> inertia_vertical;
  Vector2 com = Vector2::Zero();  ///< centre of mass in the body frame, m
};

/// Options of an angle coordinate.
struct AngleOptions {
  AngleReference reference = AngleReference::Absolute;
  AngleSense sense = AngleSense::CounterClockwise;
  /// The body's angle (counter-clockwise, in its reference) when the coordinate is 0, rad.
  double offset = 0.0;
  /// A root joint whose angle is not a coordinate of its own: the body turns by `per_y` rad per
  /// metre of the joint's y coordinate (a springboard's tip, whose slope follows its deflection,
  /// 3 / (2 l)). 0: the angle stays at `offset`.
  double per_y = 0.0;
};

/// Which motion of the base a base coordinate describes.
enum class BaseAxis {
  X,     ///< horizontal translation xb of the base frame in the plane, m
  Y,     ///< vertical translation yb, m
  Tilt,  ///< in-plane tilt phib of the base frame, counter-clockwise, rad
  Spin,  ///< spin beta of the plane about the vertical axis x = -spin_radius, rad
};

/// How a base coordinate moves.
enum class BaseMode {
  Prescribed,  ///< its motion is known (the reduction, Eq. 9-11): it is not integrated
  Dynamic,     ///< it obeys Eq. 14: inertia, damping, stiffness, servo, and the body's reaction
};

/// The base's own actuator: a PID servo followed by a large gain (Eq. 14's nu_2),
/// nu_2 = gain (kp e + ki integral(e) + kd de/dt), e = target - coordinate.
struct ServoSpec {
  double gain = 0.0;  ///< 0 disables the servo
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
};

/// One coordinate of the base.
struct BaseCoordinateSpec {
  BaseAxis axis = BaseAxis::X;
  BaseMode mode = BaseMode::Prescribed;
  /// Prescribed: the motion. Dynamic: the servo's target and the initial state.
  MotionProfile profile = MotionProfile::constant(0.0);
  double inertia = 0.0;    ///< dynamic only: kg (translation) or kg m^2 (tilt, spin), > 0
  double damping = 0.0;    ///< dynamic only: N s/m or N m s/rad, >= 0
  double stiffness = 0.0;  ///< dynamic only: N/m or N m/rad, >= 0, about 0
  ServoSpec servo;         ///< dynamic only
  /// Dynamic only: a constant generalised force on the coordinate (N or N m), added to the
  /// servo's in the drive's load: a float's buoyancy at rest (docs/surf.md).
  double load = 0.0;
  /// Dynamic only: the drive's load (servo and `load`) never pulls below zero: water pushes a
  /// float up but cannot hold it down as it leaves the surface.
  bool push_only = false;
};

/// Key of a base axis in scenario files: x, y, tilt, spin.
const char* to_string(BaseAxis axis);

/// Default name of a base coordinate: xb, yb, phib, beta.
std::string default_base_coordinate_name(BaseAxis axis);

/// Actuator: a torque between two bodies (a hip muscle pair, an ankle torque against the base).
struct ActuatorSpec {
  std::string name;
  std::string body;           ///< the torque acts on this body, positive along `sense`
  std::string reaction_body;  ///< and its reaction on this one; empty: no reaction (external)
  AngleSense sense = AngleSense::CounterClockwise;
};

/// A term of a body-frame origin: R(theta_frame) (constant + direction * q[coordinate]).
struct TranslationTerm {
  int frame = -1;  ///< body whose rotation applies; -1: the plane frame (no rotation)
  Vector2 constant = Vector2::Zero();
  int coordinate = -1;  ///< -1: a constant term
  Vector2 direction = Vector2::Zero();
};

/// A pair of coordinates i <= j that a body's mass couples, as offsets into the storage of a
/// 2 x n Jacobian (column-major: 2 i and 2 j) and of the n x n mass matrix (M(j, i): j + n i).
struct MassPair {
  int column_i = 0, column_j = 0, entry = 0;
};

/// A compiled body. Body 0 is the base; every other body's parent has a lower index.
struct Body {
  std::string name;
  double mass = 0.0, inertia = 0.0, inertia_vertical = 0.0;
  Vector2 com = Vector2::Zero();
  int parent = -1;
  /// Angle (counter-clockwise, in S): angle_offset + sum over angle_terms of coefficient * q[k].
  double angle_offset = 0.0;
  std::vector<std::pair<int, double>> angle_terms;
  VectorN angle_jacobian;  ///< d angle / dq, dense (dim num_coordinates)
  /// Origin of the body frame: parent's origin + sum of these (in S).
  std::vector<TranslationTerm> origin_terms;
  /// The coordinates the body's position and angle depend on, ascending: the only columns of
  /// its Jacobians that can be non-zero (the algorithms loop over these, not over all of q).
  std::vector<int> dependencies;
  /// The pairs i <= j of dependencies whose product J_i' J_j changes with q, as offsets: the
  /// entries of M the body adds to at each q (the constant pairs are in Model::constant_mass).
  std::vector<MassPair> mass_pairs;
  /// Its tree's root joint leaves x, y and the angle to free coordinates: out of the plane, only
  /// its contacts carry it (contact/out_of_plane.hpp); a fixed, railed or driven root carries
  /// its tree itself.
  bool held_by_contacts = false;
};

/// A named point fixed on a body.
struct Point {
  std::string name;
  int body = 0;
  Vector2 local = Vector2::Zero();  ///< in the body frame, m
};

/// A compiled driven coordinate: a base coordinate (Coordinate::is_base), or a body coordinate
/// given a drive (ModelBuilder::drive_coordinate; its spec's axis is meaningless).
struct BaseCoordinate {
  BaseCoordinateSpec spec;
  std::string name;
  int index = 0;  ///< position in q
};

/// What a coordinate is, for labels and units.
struct Coordinate {
  std::string name;
  bool is_angle = false;  ///< rad (else m)
  bool is_base = false;
  /// Index into Model::base_coordinates() of its drive: every base coordinate has one, a body
  /// coordinate has one if driven (ModelBuilder::drive_coordinate), else -1 (free).
  int base = -1;
};

/// A frame that moves forwards (along x cross y, out of the plane) at `speed` and turns about the
/// vertical at psidot = speed * curvature_gain * q[coordinate]: a skateboard's heading, steered
/// by the board's roll. Every body feels the turning frame's in-plane inertial loads: -m v psidot
/// along x (the frame's centripetal acceleration) and m psidot^2 x (centrifugal); the Coriolis and
/// Euler loads act out of the plane. psidot > 0 turns towards +x.
struct TurningFrame {
  int coordinate = -1;          ///< index in q (-1: no turning frame)
  double speed = 0.0;           ///< m/s
  double curvature_gain = 0.0;  ///< 1/m per unit of the coordinate
  double rate(const VectorN& q) const { return speed * curvature_gain * q[coordinate]; }
};

/// The immutable model. Build with ModelBuilder.
class Model {
 public:
  int num_coordinates() const { return static_cast<int>(coordinates_.size()); }
  int num_body_coordinates() const { return num_body_coordinates_; }
  int num_actuators() const { return static_cast<int>(actuators_.size()); }
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Point>& points() const { return points_; }
  const std::vector<ActuatorSpec>& actuators() const { return actuators_; }
  const std::vector<BaseCoordinate>& base_coordinates() const { return base_; }
  /// Generalized force of unit actuator inputs: tau = actuator_map * u (dim n x num_actuators).
  const Eigen::MatrixXd& actuator_map() const { return actuator_map_; }
  /// The part of M that does not depend on q, in its lower triangle (the upper is zero): the
  /// bodies' rotational inertias, the base's inertias and the constant pairs of Jacobian
  /// columns. mass_matrix starts from it and adds each body's mass_pairs.
  const MatrixN& constant_mass() const { return constant_mass_; }
  double gravity() const { return gravity_; }  ///< m/s^2, along -y
  bool has_spin() const { return spin_index_ >= 0; }
  int spin_index() const { return spin_index_; }       ///< index of beta in q, -1 without spin
  double spin_radius() const { return spin_radius_; }  ///< distance of the axis from x = 0, m
  bool has_turning_frame() const { return turning_.coordinate >= 0; }
  const TurningFrame& turning_frame() const { return turning_; }
  const std::string& name() const { return name_; }

  /// Index of a coordinate by name; throws InputError naming `field` if unknown.
  int coordinate_index(const std::string& name, const std::string& field = "coordinate") const;
  /// Index of a body by name; throws InputError naming `field` if unknown.
  int body_index(const std::string& name, const std::string& field = "body") const;
  /// The point by name; throws InputError naming `field` if unknown.
  const Point& point(const std::string& name, const std::string& field = "point") const;
  /// Index of an actuator by name; throws InputError naming `field` if unknown.
  int actuator_index(const std::string& name, const std::string& field = "actuator") const;
  /// Total mass of the bodies carried by the base (the base itself excluded), kg.
  double body_mass() const;

 private:
  friend class ModelBuilder;
  std::string name_;
  std::vector<Coordinate> coordinates_;
  int num_body_coordinates_ = 0;
  std::vector<Body> bodies_;
  std::vector<Point> points_;
  std::vector<ActuatorSpec> actuators_;
  std::vector<BaseCoordinate> base_;
  Eigen::MatrixXd actuator_map_;
  MatrixN constant_mass_;
  double gravity_ = 9.81;
  int spin_index_ = -1;
  double spin_radius_ = 0.0;
  TurningFrame turning_;
};

/// Describes a model step by step; `build()` validates and compiles it.
///
/// \code
///   ModelBuilder b("pendulum");
///   b.add_body({.name = "link", .mass = 1.0, .inertia = 0.0, .com = {0.0, -1.0}});
///   b.add_revolute("platform", "link", {0, 0}, {0, 0}, "th");
///   Model model = b.build();
/// \endcode
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string model_name, std::string base_name = "platform");
  const std::string& base_name() const { return base_name_; }

  /// Adds a body; it gets its joint from add_floating or add_revolute.
  ModelBuilder& add_body(BodySpec body);
  /// Joins `child` to the base by a floating joint: coordinates (x_name, y_name) are the position
  /// of the child's point `child_point` in the base frame, `angle_name` its angle.
  ModelBuilder& add_floating(const std::string& child,
                             const std::string& x_name,
                             const std::string& y_name,
                             const std::string& angle_name,
                             Vector2 child_point = Vector2::Zero(),
                             AngleOptions angle = {});
  /// Joins `child` to the base by a planar joint with any subset of the floating joint's
  /// coordinates: an empty name fixes that one, x or y of `child_point` at `fixed` (base frame,
  /// m), the angle at `angle.offset`. A cart on a rail is (x), a welded body (). The root of a
  /// subsystem: a board, a box, a cart (docs/model.md).
  ModelBuilder& add_planar(const std::string& child,
                           const std::string& x_name,
                           const std::string& y_name,
                           const std::string& angle_name,
                           Vector2 child_point = Vector2::Zero(),
                           AngleOptions angle = {},
                           Vector2 fixed = Vector2::Zero());
  /// Joins `child` to `parent` (a body or the base) by a revolute joint at `parent_point` (parent
  /// frame) = `child_point` (child frame), with angle coordinate `angle_name`.
  ModelBuilder& add_revolute(const std::string& parent,
                             const std::string& child,
                             Vector2 parent_point,
                             Vector2 child_point,
                             const std::string& angle_name,
                             AngleOptions angle = {});
  /// Names a point fixed on a body (or the base).
  ModelBuilder& add_point(const std::string& name, const std::string& body, Vector2 local);
  /// Adds an actuator.
  ModelBuilder& add_actuator(ActuatorSpec actuator);
  /// Adds a base coordinate (at most one per axis).
  ModelBuilder& add_base_coordinate(BaseCoordinateSpec coordinate);
  /// Drives a body coordinate (a subsystem's root coordinate: a conveyor's cart, a servoed
  /// slider) as a base coordinate is driven: `prescribed` by its profile (its rows move to the
  /// right-hand side, Eq. 9-11), or `dynamic`, with the spec's inertia (>= 0, added to its
  /// bodies' own), damping, stiffness and servo (Eq. 14). `axis` is ignored. At most one drive
  /// per coordinate.
  ModelBuilder& drive_coordinate(const std::string& coordinate, BaseCoordinateSpec drive);
  /// Distance of the spin axis from the plane's x = 0 (axis at x = -radius), m.
  ModelBuilder& set_spin_radius(double radius);
  /// Gravitational acceleration, m/s^2, >= 0, along -y.
  ModelBuilder& set_gravity(double g);
  double gravity() const { return gravity_; }
  /// The bodies' masses summed (kg), as added so far.
  double total_mass() const;
  /// The plane moves forwards at `speed` and turns at speed * curvature_gain * `coordinate`
  /// (TurningFrame): a skateboard's lean steering.
  ModelBuilder& set_turning_frame(const std::string& coordinate,
                                  double speed,
                                  double curvature_gain);

  /// Validates the description (every error names the field, the value and the rule) and
  /// returns the immutable model.
  Model build() const;

 private:
  struct JointSpec {
    bool floating = false;  ///< a planar joint to the base (empty coordinate names are fixed)
    bool planar = false;    ///< added by add_planar: names may be empty
    Vector2 fixed = Vector2::Zero();
    std::string parent, child;
    Vector2 parent_point = Vector2::Zero(), child_point = Vector2::Zero();
    std::string x_name, y_name, angle_name;
    AngleOptions angle;
  };
  std::string name_, base_name_;
  std::vector<BodySpec> bodies_;
  std::vector<JointSpec> joints_;
  std::vector<std::tuple<std::string, std::string, Vector2>> points_;
  std::vector<ActuatorSpec> actuators_;
  std::vector<BaseCoordinateSpec> base_;
  std::vector<std::pair<std::string, BaseCoordinateSpec>> drives_;
  double spin_radius_ = 0.0;
  double gravity_ = 9.81;
  std::string turning_coordinate_;
  double turning_speed_ = 0.0, turning_gain_ = 0.0;
};

}  // namespace sepdyn
