#include "sepdyn/contact/out_of_plane.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sepdyn {

void out_of_plane_loads(const Model& model,
                        const Data& data,
                        const std::vector<Contact>& contacts,
                        const ModeSet& modes,
                        const std::vector<ContactKinematics>& kinematics,
                        double betadd,
                        OutOfPlaneLoads& out) {
  out = OutOfPlaneLoads{};
  if (!model.has_spin()) return;
  const double betad = data.qd[model.spin_index()], r = model.spin_radius();
  // the supports, their radii and the height they stand at: the active contacts of a body held
  // by its contacts against the base or a body its joint holds (a prescribed deck, a cart on
  // its rail); contacts between two contact-held bodies pass the load on within the sum
  const auto& bodies = model.bodies();
  std::array<std::size_t, kMaxConstraints / 2> supports{};
  std::size_t n = 0;
  double height = 0.0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const bool supports_a_held_body =
        bodies[static_cast<std::size_t>(contacts[c].body)].held_by_contacts &&
        !bodies[static_cast<std::size_t>(contacts[c].surface)].held_by_contacts;
    if (!supports_a_held_body || modes.mode[c] == ContactMode::Separated) continue;
    supports[n++] = c;
    height += kinematics[c].point_position.y();
  }
  if (n > 0) height /= static_cast<double>(n);
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    if (!bodies[b].held_by_contacts) continue;
    const BodyKinematics& k = data.bodies[b];
    const double rho = r + k.com.x();
    const double f = bodies[b].mass * (rho * betadd + 2.0 * k.com_velocity.x() * betad);
    out.force += f;
    out.moment_axis += rho * f + bodies[b].inertia_vertical * betadd;
    // e_beta = -z: the force's moment about the radial axis is -(y - height) f; the body's
    // spin in the plane, turned by the plane's, needs betad I omega about it
    out.moment_radial += -(k.com.y() - height) * f + betad * bodies[b].inertia * k.omega;
  }
  // the contacts' shares: sum F_c = force, sum rho_c F_c = moment_axis
  if (n == 0) {
    out.determined = false;
    out.moment_yaw_left = out.moment_axis;
    return;
  }
  std::array<double, kMaxConstraints / 2> rho{};
  for (std::size_t i = 0; i < n; ++i) rho[i] = r + kinematics[supports[i]].point_position.x();
  if (n == 1) {
    out.lateral[supports[0]] = out.force;
    out.moment_yaw_left = out.moment_axis - rho[0] * out.force;
    return;
  }
  // least norm of A F = [force, moment_axis], A = [1 ... 1; rho_1 ... rho_n]: F = A' (A A')^-1 b
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rho[i];
    s0 += 1.0;
    s1 += x;
    s2 += x * x;
  }
  const double det = s0 * s2 - s1 * s1;
  if (!(std::abs(det) > 1e-12 * s2 * s0)) {  // every support at one radius
    for (std::size_t i = 0; i < n; ++i) out.lateral[supports[i]] = out.force / s0;
    out.moment_yaw_left = out.moment_axis - s1 / s0 * out.force;
    out.determined = false;
    return;
  }
  const double a = (s2 * out.force - s1 * out.moment_axis) / det;
  const double c = (-s1 * out.force + s0 * out.moment_axis) / det;
  for (std::size_t i = 0; i < n; ++i) out.lateral[supports[i]] = a + c * rho[i];
  out.determined = n == 2;
}

}  // namespace sepdyn
