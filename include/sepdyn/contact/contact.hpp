#pragma once
/// \file
/// Contacts between a point of a body and a surface: the base's, or a segment of another body
/// (paper Eq. 3-6).
///
/// A contact is written as the position of the body point P relative to the surface point Q,
/// expressed in the contact frame (tangent t, normal n) fixed in the surface's body B (the base,
/// or any other body: a foot against the other leg):
/// \f[ g = [t\; n]^T \big(R_B^T (p_P - o_B) - c_Q\big) \f]
/// One constraint gives both subsystems their force (the body gets W^T lambda through P's
/// Jacobian, the base the opposite through its own coordinates), so Gamma_1 = -Gamma_2 holds by
/// construction. lambda = [shear, normal] is the force of the base on the body in the contact
/// frame (N).

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sepdyn/dynamics/kinematics.hpp"

namespace sepdyn {

/// State of a contact.
enum class ContactMode {
  Stuck,      ///< pinned: tangential and normal constraints
  Sliding,    ///< normal constraint, Coulomb friction mu_k lambda_n against the slip
  Separated,  ///< no constraint; the gap is monitored
};

/// Name of a mode ("stuck", "sliding", "separated").
const char* to_string(ContactMode mode);

/// A compliant contact's law (instead of the rigid constraint): with penetration d = -g_n >= 0
/// and its rate, the normal force is max(0, k d^p + c d^q dd/dt) (q = 0 for a spring-damper,
/// q = p for Hunt-Crossley) and friction is Coulomb's regularised, -mu_k N tanh(v_t / v_f).
struct Compliance {
  enum class Law { SpringDamper, HuntCrossley } law = Law::SpringDamper;
  double stiffness = 0.0;           ///< k > 0, N/m^p
  double damping = 0.0;             ///< c >= 0 (N s/m for the spring-damper, s/m times k's units
                                    ///< for Hunt-Crossley)
  double exponent = 1.0;            ///< p >= 1 (1.5: Hertz)
  double friction_velocity = 1e-4;  ///< v_f > 0, m/s
  /// The force [shear, normal] of the surface on the point at gap g and gap rate v.
  Vector2 force(const Vector2& g, const Vector2& v, double mu) const;
  /// The elastic energy k d^(p+1) / (p+1) stored at gap g, J.
  double elastic_energy(const Vector2& g) const;
  /// The normal force's elastic part k d^p at gap g, N.
  double elastic_force(const Vector2& g) const;
};

/// Description of one contact.
struct ContactSpec {
  std::string name;   ///< e.g. "foot2"
  std::string point;  ///< name of a model point on a body
  /// The body that carries the surface (empty: the base). Q, the normal and the extent are in
  /// its frame; it takes the reaction of the force through its own coordinates.
  std::string surface;
  Vector2 base_point = Vector2::Zero();   ///< Q in the surface body's frame, m
  Vector2 normal = Vector2::UnitY();      ///< surface normal in that frame (normalised)
  double friction_static = 1.0;           ///< mu_s >= 0
  double friction_kinetic = 1.0;          ///< mu_k >= 0, <= mu_s
  ContactMode mode = ContactMode::Stuck;  ///< initial mode
  /// The surface is the segment from base_point + extent[0] t to base_point + extent[1] t
  /// (t the tangent, m; infinite by default): a sliding contact that reaches an end leaves it,
  /// and a separated one touches down only between the ends (the board's edge is not a contact).
  Vector2 extent{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  /// Unilateral (the default): the contact lifts off when its normal force reaches 0, slips when
  /// the friction cone is left, and touches down again; bilateral: pinned whatever the force.
  bool unilateral = true;
  /// Newton's coefficient of restitution at touchdown, in [0, 1]: the normal velocity after the
  /// impact is -restitution times the arriving one (0: plastic, the default).
  double restitution = 0.0;
  /// Compliant instead of rigid: no constraint, the force from the law (an independent
  /// cross-check of the rigid model). Modes, events and impacts do not apply to it.
  std::optional<Compliance> compliance;
  /// A wheel: `point` is its centre and this its radius (m, > 0); stuck means rolling without
  /// slipping, sliding is skidding against the contact point's slip. 0: a point contact.
  double radius = 0.0;
  /// A wheel's rolling resistance coefficient c_rr (>= 0): the surface's moment on the wheel is
  /// bounded by c_rr R lambda_n (the force c_rr lambda_n at its axle, for a free wheel). It holds
  /// a wheel that does not turn against the surface (ModeSet::roll 0) and opposes one that
  /// does, -c_rr R lambda_n sign(w_wheel - w_surface) (roll +1 or -1): Coulomb's law on the
  /// rotation. 0: rolls freely.
  double rolling_resistance = 0.0;
};

/// The mode of every contact, and the slip direction (+1 or -1 along the tangent, the
/// direction the body point moves relative to the base) of each sliding one.
struct ModeSet {
  std::vector<ContactMode> mode;
  std::vector<int> slip;
  /// Where along the surface a stuck contact is held: its tangential gap (m) when it stuck or
  /// touched down (0: at the contact's base point).
  std::vector<double> anchor;
  /// A wheel with rolling resistance, while it touches: 0 held from turning against the
  /// surface, +1 or -1 the way it turns (w_wheel - w_surface), its resistance against it.
  std::vector<int> roll;
  ModeSet() = default;
  ModeSet(std::initializer_list<ContactMode> modes)
      : mode(modes), slip(modes.size(), 0), anchor(modes.size(), 0.0), roll(modes.size(), 0) {}
  explicit ModeSet(std::vector<ContactMode> modes)
      : mode(std::move(modes)),
        slip(mode.size(), 0),
        anchor(mode.size(), 0.0),
        roll(mode.size(), 0) {}
  bool operator==(const ModeSet&) const = default;
};

/// A compiled contact.
struct Contact {
  ContactSpec spec;
  int body = 0;                        ///< body index of P
  int surface = 0;                     ///< body index of the surface (0: the base)
  Vector2 local = Vector2::Zero();     ///< P in that body's frame
  Vector2 tangent = Vector2::UnitX();  ///< t = -S n (so n = +y gives t = +x)
  Vector2 normal = Vector2::UnitY();
  /// Distance along the surface from P's foot to the nearer end (negative beyond an end; +inf
  /// on an infinite surface), from the tangential gap.
  /// d(theta_wheel - theta_surface) / dq, constant (the angles are linear in q): a wheel with
  /// rolling resistance's rotation against its surface, which the resistance acts along.
  VectorN roll_jacobian;
  /// No friction at all (mu_s = mu_k = 0): it never sticks, and slides either way alike.
  bool frictionless() const { return spec.friction_static == 0.0 && spec.friction_kinetic == 0.0; }
  bool resists_rolling() const { return spec.rolling_resistance > 0.0; }
  /// The largest moment the rolling resistance gives at normal force `normal`, N m.
  double rolling_bound(double normal_force) const {
    return spec.rolling_resistance * spec.radius * normal_force;
  }
  double edge_distance(double tangential_gap) const {
    return std::min(tangential_gap - spec.extent[0], spec.extent[1] - tangential_gap);
  }
};

/// Validates contact specs against a model (names, points, normals, friction).
std::vector<Contact> compile_contacts(const Model& model, const std::vector<ContactSpec>& specs);

/// Gap, gap rate and their Jacobian for one contact, in the contact frame (row 0 tangent,
/// row 1 normal).
struct ContactKinematics {
  Vector2 gap = Vector2::Zero();             ///< m
  Vector2 gap_rate = Vector2::Zero();        ///< m/s
  Matrix2N jacobian;                         ///< d gap / dq (2 x n)
  Vector2 bias = Vector2::Zero();            ///< Jdot qd, m/s^2
  Vector2 point_position = Vector2::Zero();  ///< P in S, m
  /// Where P is along the surface: its distance along the tangent from the contact's point, m
  /// (gap[0] for a point; a wheel's gap[0] adds the arc it has rolled). What the extent bounds.
  double along = 0.0;
  /// A wheel's rotation rate against its surface, w_wheel - w_surface, rad/s (0 for a point).
  double roll_rate = 0.0;
};

/// Gap kinematics of `contact`; needs forward_kinematics on `data` first. Allocation-free.
void contact_kinematics(const Model& model,
                        const Data& data,
                        const Contact& contact,
                        ContactKinematics& out);

/// Rotation of the base frame into S; needs forward_kinematics first.
Matrix2 base_rotation(const Data& data);

}  // namespace sepdyn
