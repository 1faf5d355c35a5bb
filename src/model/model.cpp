#include "sepdyn/model/model.hpp"

#include <cmath>
#include <map>
#include <set>

#include "sepdyn/common/error.hpp"

namespace sepdyn {
namespace {

bool finite(const Vector2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

// a point as a message shows it, "[x, y]", formatted only when a check fails
struct Shown {
  const Vector2& v;
};
std::ostream& operator<<(std::ostream& out, const Shown& p) {
  return out << "[" << p.v.x() << ", " << p.v.y() << "]";
}

}  // namespace

const char* to_string(BaseAxis axis) {
  switch (axis) {
    case BaseAxis::X:
      return "x";
    case BaseAxis::Y:
      return "y";
    case BaseAxis::Tilt:
      return "tilt";
    case BaseAxis::Spin:
      return "spin";
  }
  return "?";
}

namespace {

// angle terms as coordinate -> coefficient
using AngleTerms = std::map<int, double>;

}  // namespace

std::string default_base_coordinate_name(BaseAxis axis) {
  switch (axis) {
    case BaseAxis::X:
      return "xb";
    case BaseAxis::Y:
      return "yb";
    case BaseAxis::Tilt:
      return "phib";
    case BaseAxis::Spin:
      return "beta";
  }
  return "?";
}

namespace {

// index of the element named `name`, or InputError listing the names there are
template <typename T>
int find_named(const std::vector<T>& items,
               const std::string& name,
               const std::string& field,
               const std::string& what,
               const std::string& model) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  std::string known;
  for (const auto& item : items) known += (known.empty() ? "" : ", ") + item.name;
  throw InputError(detail::field_message(
      field, "'" + name + "'",
      "unknown " + what + " of model '" + model + "' (known: " + known + ")"));
}

}  // namespace

int Model::coordinate_index(const std::string& name, const std::string& field) const {
  return find_named(coordinates_, name, field, "coordinate", name_);
}

int Model::body_index(const std::string& name, const std::string& field) const {
  return find_named(bodies_, name, field, "body", name_);
}

const Point& Model::point(const std::string& name, const std::string& field) const {
  return points_[static_cast<std::size_t>(find_named(points_, name, field, "point", name_))];
}

int Model::actuator_index(const std::string& name, const std::string& field) const {
  return find_named(actuators_, name, field, "actuator", name_);
}

double Model::body_mass() const {
  double m = 0.0;
  for (std::size_t b = 1; b < bodies_.size(); ++b) m += bodies_[b].mass;
  return m;
}

ModelBuilder::ModelBuilder(std::string model_name, std::string base_name)
    : name_(std::move(model_name)), base_name_(std::move(base_name)) {}

ModelBuilder& ModelBuilder::add_body(BodySpec body) {
  bodies_.push_back(std::move(body));
  return *this;
}

ModelBuilder& ModelBuilder::add_floating(const std::string& child,
                                         const std::string& x_name,
                                         const std::string& y_name,
                                         const std::string& angle_name,
                                         Vector2 child_point,
                                         AngleOptions angle) {
  JointSpec j;
  j.floating = true;
  j.parent = base_name_;
  j.child = child;
  j.child_point = child_point;
  j.x_name = x_name;
  j.y_name = y_name;
  j.angle_name = angle_name;
  j.angle = angle;
  joints_.push_back(std::move(j));
  return *this;
}

ModelBuilder& ModelBuilder::add_planar(const std::string& child,
                                       const std::string& x_name,
                                       const std::string& y_name,
                                       const std::string& angle_name,
                                       Vector2 child_point,
                                       AngleOptions angle,
                                       Vector2 fixed) {
  add_floating(child, x_name, y_name, angle_name, child_point, angle);
  joints_.back().planar = true;
  joints_.back().fixed = fixed;
  return *this;
}

ModelBuilder& ModelBuilder::add_revolute(const std::string& parent,
                                         const std::string& child,
                                         Vector2 parent_point,
                                         Vector2 child_point,
                                         const std::string& angle_name,
                                         AngleOptions angle) {
  JointSpec j;
  j.parent = parent;
  j.child = child;
  j.parent_point = parent_point;
  j.child_point = child_point;
  j.angle_name = angle_name;
  j.angle = angle;
  joints_.push_back(std::move(j));
  return *this;
}

ModelBuilder& ModelBuilder::add_point(const std::string& name,
                                      const std::string& body,
                                      Vector2 local) {
  points_.emplace_back(name, body, local);
  return *this;
}

ModelBuilder& ModelBuilder::add_actuator(ActuatorSpec actuator) {
  actuators_.push_back(std::move(actuator));
  return *this;
}

ModelBuilder& ModelBuilder::drive_coordinate(const std::string& coordinate,
                                             BaseCoordinateSpec drive) {
  drives_.emplace_back(coordinate, std::move(drive));
  return *this;
}

ModelBuilder& ModelBuilder::add_base_coordinate(BaseCoordinateSpec coordinate) {
  base_.push_back(std::move(coordinate));
  return *this;
}

ModelBuilder& ModelBuilder::set_spin_radius(double radius) {
  spin_radius_ = radius;
  return *this;
}

ModelBuilder& ModelBuilder::set_turning_frame(const std::string& coordinate,
                                              double speed,
                                              double curvature_gain) {
  turning_coordinate_ = coordinate;
  turning_speed_ = speed;
  turning_gain_ = curvature_gain;
  return *this;
}

ModelBuilder& ModelBuilder::set_gravity(double g) {
  gravity_ = g;
  return *this;
}

namespace {

// M's part that does not depend on q, in its lower triangle: the bodies' rotational inertia
// (angles are linear in q), the base's inertia, and m e_i' e_j for the pairs of a body's
// Jacobian columns that are constant (a translation in the plane frame, such as a floating
// root's x and y on a base that does not tilt, once build() has moved such terms there). The
// other pairs go to each body's mass_pairs, evaluated at each q.
MatrixN split_mass_pairs(std::vector<Body>& bodies,
                         const std::vector<BaseCoordinate>& base,
                         int n) {
  MatrixN constant = MatrixN::Zero(n, n);
  std::vector<std::map<int, Vector2>> constant_columns(bodies.size());
  std::vector<std::set<int>> moving_columns(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Body& body = bodies[b];
    std::map<int, Vector2>& fixed = constant_columns[b];
    std::set<int>& moving = moving_columns[b];
    if (body.parent >= 0) {
      fixed = constant_columns[static_cast<std::size_t>(body.parent)];
      moving = moving_columns[static_cast<std::size_t>(body.parent)];
    }
    for (const TranslationTerm& t : body.origin_terms) {
      if (t.frame >= 0) {  // a turning frame: its angle's columns, and a slide along it, vary
        for (const auto& [k, coefficient] : bodies[static_cast<std::size_t>(t.frame)].angle_terms)
          moving.insert(k);
        if (t.coordinate >= 0) moving.insert(t.coordinate);
      } else if (t.coordinate >= 0) {
        auto [it, added] = fixed.emplace(t.coordinate, t.direction);
        if (!added) it->second += t.direction;
      }
    }
    for (const auto& [k, coefficient] : body.angle_terms) moving.insert(k);
    if (b == 0) continue;  // the base's own mass is not part of the model's bodies
    for (auto i = body.dependencies.begin(); i != body.dependencies.end(); ++i) {
      for (auto j = i; j != body.dependencies.end(); ++j) {
        if (moving.count(*i) || moving.count(*j)) {
          body.mass_pairs.push_back({2 * *i, 2 * *j, *j + n * *i});
        } else {
          constant(*j, *i) += body.mass * fixed.at(*i).dot(fixed.at(*j));
        }
      }
    }
    for (const auto& [i, ci] : body.angle_terms) {
      for (const auto& [j, cj] : body.angle_terms) {
        if (i >= j) constant(i, j) += body.inertia * ci * cj;
      }
    }
  }
  for (const BaseCoordinate& c : base) constant(c.index, c.index) += c.spec.inertia;
  return constant;
}

}  // namespace

namespace {
// a dynamic drive's damping, stiffness and servo gains
void check_drive(const BaseCoordinateSpec& c, const std::string& f) {
  check_input(std::isfinite(c.damping) && c.damping >= 0.0, f + ".damping", c.damping,
              "must be finite and >= 0");
  check_input(std::isfinite(c.stiffness) && c.stiffness >= 0.0, f + ".stiffness", c.stiffness,
              "must be finite and >= 0");
  check_input(std::isfinite(c.servo.gain) && c.servo.gain >= 0.0, f + ".servo.gain", c.servo.gain,
              "must be finite and >= 0");
  check_input(std::isfinite(c.load), f + ".load", c.load, "must be finite (N or N m)");
  for (auto [name, v] : {std::pair{"kp", c.servo.kp}, {"ki", c.servo.ki}, {"kd", c.servo.kd}}) {
    check_input(std::isfinite(v) && v >= 0.0, f + ".servo." + name, v, "must be finite and >= 0");
  }
}
}  // namespace

double ModelBuilder::total_mass() const {
  double m = 0.0;
  for (const BodySpec& b : bodies_) m += b.mass;
  return m;
}

Model ModelBuilder::build() const {
  Model m;
  m.name_ = name_;
  check_input(!base_name_.empty(), "model.base.name", "''", "must not be empty");
  check_input(std::isfinite(gravity_) && gravity_ >= 0.0, "model.gravity", gravity_,
              "must be finite and >= 0 (m/s^2, acting along -y)");
  check_input(std::isfinite(spin_radius_), "model.base.spin_radius", spin_radius_,
              "must be finite (m)");
  m.gravity_ = gravity_;
  m.spin_radius_ = spin_radius_;

  // bodies
  std::map<std::string, int> spec_of;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodySpec& b = bodies_[i];
    const std::string f = "model.bodies[" + std::to_string(i) + "]";
    check_input(!b.name.empty(), f + ".name", "''", "must not be empty");
    check_input(b.name != base_name_, f + ".name", "'" + b.name + "'",
                "is the base's name; give the body another one");
    check_input(spec_of.count(b.name) == 0, f + ".name", "'" + b.name + "'",
                "is used by another body; names must be unique");
    const std::string fb = "model.bodies." + b.name;
    check_input(std::isfinite(b.mass) && b.mass >= 0.0, fb + ".mass", b.mass,
                "must be finite and >= 0 (kg)");
    check_input(std::isfinite(b.inertia) && b.inertia >= 0.0, fb + ".inertia", b.inertia,
                "must be finite and >= 0 (kg m^2 about the centre of mass)");
    if (b.inertia_vertical) {
      check_input(std::isfinite(*b.inertia_vertical) && *b.inertia_vertical >= 0.0,
                  fb + ".inertia_vertical", *b.inertia_vertical, "must be finite and >= 0");
    }
    check_input(finite(b.com), fb + ".com", Shown{b.com}, "must be finite (m, body frame)");
    spec_of[b.name] = static_cast<int>(i);
  }
  check_input(!bodies_.empty(), "model.bodies", 0, "a model needs at least one body");

  // the base body and its frame
  Body base;
  base.name = base_name_;
  m.bodies_.push_back(base);
  std::map<std::string, int> index_of{{base_name_, 0}};

  // base coordinates, validated now, appended after the body coordinates
  std::set<BaseAxis> axes;
  for (std::size_t i = 0; i < base_.size(); ++i) {
    const BaseCoordinateSpec& c = base_[i];
    const std::string f = std::string("model.base.") + to_string(c.axis);
    check_input(axes.insert(c.axis).second, f, "repeated", "each base axis may appear once");
    if (c.mode == BaseMode::Dynamic) {
      check_input(std::isfinite(c.inertia) && c.inertia > 0.0, f + ".inertia", c.inertia,
                  "a dynamic base coordinate needs a finite inertia > 0");
      check_drive(c, f);
    }
  }

  // body coordinates and bodies in joint order (a parent must come before its children)
  std::set<std::string> coordinate_names;
  auto add_coordinate = [&](const std::string& name, bool is_angle, const std::string& field) {
    check_input(!name.empty(), field, "''", "a coordinate needs a name");
    check_input(coordinate_names.insert(name).second, field, "'" + name + "'",
                "is used by another coordinate; names must be unique");
    m.coordinates_.push_back({name, is_angle, false, -1});
    return static_cast<int>(m.coordinates_.size()) - 1;
  };
  std::vector<AngleTerms> angle_terms{{}};
  std::vector<double> angle_offsets{0.0};
  std::set<std::string> jointed;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointSpec& j = joints_[i];
    const std::string f = "model.joints[" + std::to_string(i) + "]";
    check_input(spec_of.count(j.child) == 1, f + ".child", "'" + j.child + "'",
                "is not a body of the model");
    check_input(jointed.insert(j.child).second, f + ".child", "'" + j.child + "'",
                "already has a joint; each body has exactly one");
    check_input(index_of.count(j.parent) == 1, f + ".parent", "'" + j.parent + "'",
                "must be the base or a body joined earlier (joints are listed parent first)");
    check_input(finite(j.parent_point), f + ".parent_point", Shown{j.parent_point},
                "must be finite");
    check_input(finite(j.child_point), f + ".child_point", Shown{j.child_point}, "must be finite");
    check_input(std::isfinite(j.angle.offset), f + ".angle_offset", j.angle.offset,
                "must be finite");
    const BodySpec& spec = bodies_[spec_of[j.child]];
    Body body;
    body.name = spec.name;
    body.mass = spec.mass;
    body.inertia = spec.inertia;
    body.inertia_vertical = spec.inertia_vertical.value_or(spec.inertia);
    body.com = spec.com;
    body.parent = index_of[j.parent];
    const int self = static_cast<int>(m.bodies_.size());
    int ky = -1;  // the joint's own y coordinate, if it has one
    if (j.floating) {
      check_input(finite(j.fixed), f + ".at", Shown{j.fixed}, "must be finite");
      // a fixed translation is a constant term where the coordinate's would be
      for (const auto& [name, axis, field] :
           {std::tuple{&j.x_name, 0, ".x"}, std::tuple{&j.y_name, 1, ".y"}}) {
        const Vector2 direction = axis == 0 ? Vector2::UnitX() : Vector2::UnitY();
        if (j.planar && name->empty()) {
          body.origin_terms.push_back({0, direction * j.fixed[axis], -1, Vector2::Zero()});
        } else {
          const int k = add_coordinate(*name, false, f + field);
          if (axis == 1) ky = k;
          body.origin_terms.push_back({0, Vector2::Zero(), k, direction});
        }
      }
    } else {
      body.origin_terms.push_back({body.parent, j.parent_point, -1, Vector2::Zero()});
    }
    if (j.child_point != Vector2::Zero()) {
      body.origin_terms.push_back({self, -j.child_point, -1, Vector2::Zero()});
    }
    const bool fixed_angle = j.planar && j.angle_name.empty();
    const int ka = fixed_angle ? -1 : add_coordinate(j.angle_name, true, f + ".angle");
    AngleTerms terms;
    double offset = j.angle.offset;
    const bool relative = j.angle.reference == AngleReference::Relative;
    if (relative) {
      terms = angle_terms[body.parent];
      offset += angle_offsets[body.parent];
    }
    if (ka >= 0) terms[ka] += static_cast<double>(static_cast<int>(j.angle.sense));
    if (j.angle.per_y != 0.0) {
      check_input(std::isfinite(j.angle.per_y), f + ".angle_per_y", j.angle.per_y,
                  "must be finite (rad/m)");
      check_input(fixed_angle && ky >= 0, f + ".angle_per_y", j.angle.per_y,
                  "only a root joint with a y coordinate and no angle of its own turns with "
                  "its y");
      terms[ky] += j.angle.per_y;
    }
    angle_terms.push_back(terms);
    angle_offsets.push_back(offset);
    index_of[spec.name] = self;
    m.bodies_.push_back(std::move(body));
  }
  for (const auto& b : bodies_) {
    check_input(jointed.count(b.name) == 1, "model.bodies." + b.name, "no joint",
                "every body needs a joint (add_floating or add_revolute)");
  }
  m.num_body_coordinates_ = static_cast<int>(m.coordinates_.size());
  // the driven body coordinates, validated now, compiled after the base's
  std::vector<int> driven(m.coordinates_.size(), 0);  // 1 prescribed, 2 dynamic
  std::vector<double> drive_inertia(m.coordinates_.size(), 0.0);
  for (const auto& [name, drive] : drives_) {
    const std::string f = "model.drive." + name;
    const int k = m.coordinate_index(name, f);
    check_input(driven[static_cast<std::size_t>(k)] == 0, f, "repeated",
                "a coordinate may have one drive");
    if (drive.mode == BaseMode::Dynamic) {
      check_input(std::isfinite(drive.inertia) && drive.inertia >= 0.0, f + ".inertia",
                  drive.inertia, "must be finite and >= 0 (added to its bodies' own)");
      check_drive(drive, f);
    }
    driven[static_cast<std::size_t>(k)] = drive.mode == BaseMode::Prescribed ? 1 : 2;
    if (drive.mode == BaseMode::Dynamic) drive_inertia[static_cast<std::size_t>(k)] = drive.inertia;
  }
  const auto integrated = [&driven](int k) {
    return k >= 0 && driven[static_cast<std::size_t>(k)] != 1;
  };
  // a subsystem (a tree on the base) with integrated coordinates but neither mass nor inertia
  // has no dynamics: its mass matrix would be singular (a prescribed one needs none)
  {
    std::vector<double> weight(m.bodies_.size(), 0.0);
    std::vector<int> root(m.bodies_.size(), 0);
    for (std::size_t b = 1; b < m.bodies_.size(); ++b) {
      const int parent = m.bodies_[b].parent;
      root[b] = parent == 0 ? static_cast<int>(b) : root[static_cast<std::size_t>(parent)];
      weight[static_cast<std::size_t>(root[b])] += m.bodies_[b].mass + m.bodies_[b].inertia;
    }
    for (std::size_t b = 1; b < m.bodies_.size(); ++b) {
      if (root[b] != static_cast<int>(b)) continue;
      // a massless tree whose every integrated coordinate carries a drive's inertia (a
      // springboard's tip, its mass the bending mode's) has dynamics all the same
      bool moves = false, carried = true;
      const auto note = [&](int k) {
        if (!integrated(k)) return;
        moves = true;
        carried = carried && drive_inertia[static_cast<std::size_t>(k)] > 0.0;
      };
      for (std::size_t d = b; d < m.bodies_.size(); ++d) {
        if (root[d] != static_cast<int>(b)) continue;
        for (const TranslationTerm& t : m.bodies_[d].origin_terms) note(t.coordinate);
        for (const auto& term : angle_terms[d]) note(term.first);
      }
      check_input(!moves || weight[b] > 0.0 || carried, "model.bodies." + m.bodies_[b].name,
                  "mass 0",
                  "the subsystem rooted at " + m.bodies_[b].name +
                      " moves but has no mass or inertia (its mass matrix would be singular)");
    }
  }

  // base coordinates, in axis order
  for (BaseAxis axis : {BaseAxis::X, BaseAxis::Y, BaseAxis::Tilt, BaseAxis::Spin}) {
    for (const auto& c : base_) {
      if (c.axis != axis) continue;
      BaseCoordinate bc{c, default_base_coordinate_name(axis), 0};
      bc.index = add_coordinate(bc.name, axis == BaseAxis::Tilt || axis == BaseAxis::Spin,
                                std::string("model.base.") + to_string(axis));
      m.coordinates_.back().is_base = true;
      m.coordinates_.back().base = static_cast<int>(m.base_.size());
      switch (axis) {
        case BaseAxis::X:
          m.bodies_[0].origin_terms.push_back({-1, Vector2::Zero(), bc.index, Vector2::UnitX()});
          break;
        case BaseAxis::Y:
          m.bodies_[0].origin_terms.push_back({-1, Vector2::Zero(), bc.index, Vector2::UnitY()});
          break;
        case BaseAxis::Tilt:
          // every angle is measured in the base frame, directly (absolute) or through its
          // parents (relative), so every body turns with the base's tilt
          for (auto& terms : angle_terms) terms[bc.index] += 1.0;
          break;
        case BaseAxis::Spin:
          m.spin_index_ = bc.index;
          break;
      }
      m.base_.push_back(std::move(bc));
    }
  }
  for (const auto& [name, drive] : drives_) {
    BaseCoordinate bc{drive, name, m.coordinate_index(name, "model.drive." + name)};
    m.coordinates_[static_cast<std::size_t>(bc.index)].base = static_cast<int>(m.base_.size());
    m.base_.push_back(std::move(bc));
  }
  const int n = m.num_coordinates();
  check_input(n <= kMaxCoordinates, "model.coordinates", n,
              "at most " + std::to_string(kMaxCoordinates) + " coordinates are supported");

  for (std::size_t b = 0; b < m.bodies_.size(); ++b) {
    Body& body = m.bodies_[b];
    body.angle_offset = angle_offsets[b];
    body.angle_jacobian = VectorN::Zero(n);
    for (auto [k, coefficient] : angle_terms[b]) {
      if (coefficient == 0.0) continue;
      body.angle_terms.emplace_back(k, coefficient);
      body.angle_jacobian[k] = coefficient;
    }
  }

  // a translation in the frame of a body that never turns (a base that does not tilt) is one in
  // the plane frame, rotated once here: the kinematics then skip its rotation terms
  for (Body& body : m.bodies_) {
    for (TranslationTerm& t : body.origin_terms) {
      if (t.frame < 0) continue;
      const Body& frame = m.bodies_[static_cast<std::size_t>(t.frame)];
      if (!frame.angle_terms.empty()) continue;
      const Matrix2 r = rotation(frame.angle_offset);
      t = {-1, r * t.constant, t.coordinate, r * t.direction};
    }
  }

  // what each body's Jacobians depend on: its parent's, its angle's and its origin terms'
  for (std::size_t b = 0; b < m.bodies_.size(); ++b) {
    Body& body = m.bodies_[b];
    std::set<int> deps;
    if (body.parent >= 0) {
      const auto& p = m.bodies_[static_cast<std::size_t>(body.parent)].dependencies;
      deps.insert(p.begin(), p.end());
    }
    for (const auto& [k, coefficient] : body.angle_terms) deps.insert(k);
    for (const TranslationTerm& t : body.origin_terms) {
      if (t.coordinate >= 0) deps.insert(t.coordinate);
      if (t.frame >= 0) {
        for (const auto& [k, coefficient] :
             m.bodies_[static_cast<std::size_t>(t.frame)].angle_terms)
          deps.insert(k);
      }
    }
    body.dependencies.assign(deps.begin(), deps.end());
  }
  // a tree whose root moves in x, y and angle by free coordinates of its own is held in the
  // plane by its contacts alone; any other (a fixed, railed or driven root) by its root joint
  for (std::size_t b = 1; b < m.bodies_.size(); ++b) {
    Body& body = m.bodies_[b];
    if (body.parent > 0) {
      body.held_by_contacts = m.bodies_[static_cast<std::size_t>(body.parent)].held_by_contacts;
      continue;
    }
    int free = 0;
    for (const int k : body.dependencies) {
      const Coordinate& c = m.coordinates_[static_cast<std::size_t>(k)];
      if (!c.is_base && c.base < 0) ++free;
    }
    body.held_by_contacts = free == 3;
  }

  m.constant_mass_ = split_mass_pairs(m.bodies_, m.base_, n);

  // points
  std::set<std::string> point_names;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& [name, body, local] = points_[i];
    const std::string f = "model.points[" + std::to_string(i) + "]";
    check_input(!name.empty(), f + ".name", "''", "must not be empty");
    check_input(point_names.insert(name).second, f + ".name", "'" + name + "'",
                "is used by another point; names must be unique");
    check_input(index_of.count(body) == 1, f + ".body", "'" + body + "'",
                "is not a body of the model (nor the base)");
    check_input(finite(local), f + ".local", Shown{local}, "must be finite");
    m.points_.push_back({name, index_of[body], local});
  }

  // actuators: tau = sense * (d angle_body/dq - d angle_reaction/dq) * u
  check_input(static_cast<int>(actuators_.size()) <= kMaxActuators, "model.actuators",
              actuators_.size(), "at most " + std::to_string(kMaxActuators) + " are supported");
  m.actuator_map_ = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(actuators_.size()));
  std::set<std::string> actuator_names;
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    const ActuatorSpec& a = actuators_[i];
    const std::string f = "model.actuators[" + std::to_string(i) + "]";
    check_input(!a.name.empty(), f + ".name", "''", "must not be empty");
    check_input(actuator_names.insert(a.name).second, f + ".name", "'" + a.name + "'",
                "is used by another actuator; names must be unique");
    check_input(index_of.count(a.body) == 1, f + ".body", "'" + a.body + "'",
                "is not a body of the model (nor the base)");
    check_input(a.reaction_body.empty() || index_of.count(a.reaction_body) == 1,
                f + ".reaction_body", "'" + a.reaction_body + "'",
                "is not a body of the model (nor the base); leave empty for no reaction");
    check_input(a.reaction_body != a.body, f + ".reaction_body", "'" + a.reaction_body + "'",
                "must differ from the body it acts on");
    const double sense = static_cast<int>(a.sense);
    VectorN column = sense * m.bodies_[index_of[a.body]].angle_jacobian;
    if (!a.reaction_body.empty())
      column -= sense * m.bodies_[index_of[a.reaction_body]].angle_jacobian;
    m.actuator_map_.col(static_cast<Eigen::Index>(i)) = column;
    m.actuators_.push_back(a);
  }
  if (!turning_coordinate_.empty()) {
    check_input(std::isfinite(turning_speed_), "model.turning_frame.speed", turning_speed_,
                "must be finite (m/s)");
    check_input(std::isfinite(turning_gain_), "model.turning_frame.curvature_gain", turning_gain_,
                "must be finite (1/m)");
    check_input(!m.has_spin(), "model.turning_frame", "given",
                "a turning frame and a spinning base cannot be combined");
    m.turning_ = {m.coordinate_index(turning_coordinate_, "model.turning_frame.coordinate"),
                  turning_speed_, turning_gain_};
  }
  return m;
}

}  // namespace sepdyn
