#pragma once
/// \file
/// The loads a spinning plane puts normal to itself, which the planar model carries as
/// reactions and real supports must carry all the same.
///
/// The plane turns about the vertical axis x = -r at betad. A body's centre of mass at radius
/// rho = r + x moving radially at xd needs, along the direction of increasing beta (normal to the
/// plane), the force m (rho betadd + 2 xd betad): Euler's and Coriolis's. Its moment about the
/// spin axis, with the bodies' vertical inertias, is the spin drive's torque on the body; its
/// moment about a radial axis at the supports, with the gyroscopic moment betad I omega of each
/// body turning in the plane, has no lever arm at point contacts: a real foot carries it by its
/// width.
///
/// The supports (the active contacts on the base's surface) share the lateral load by force and
/// by moment balance about the spin axis: two contacts at different radii determine it; one
/// carries the whole force and leaves a yaw moment to its foot; otherwise the least-norm
/// distribution is taken and `determined` is false.

#include <array>
#include <vector>

#include "sepdyn/contact/contact.hpp"

namespace sepdyn {

struct OutOfPlaneLoads {
  double force = 0.0;            ///< sum over the bodies of m (rho betadd + 2 xd betad), N
  double moment_axis = 0.0;      ///< its moment about the spin axis, with sum I_vert betadd, N m
  double moment_radial = 0.0;    ///< about the radial axis at the supports' height, N m
  double moment_yaw_left = 0.0;  ///< of moment_axis, what the contacts' forces do not carry, N m
  bool determined = true;        ///< false: the contacts' shares are the least-norm ones
  /// each contact's share of `force` (0 when not supporting), N; fixed capacity, so that the
  /// loads of every sample and evaluation are found without allocating
  std::array<double, kMaxConstraints / 2> lateral{};
};

/// The loads at `data` (forward kinematics done, every rate in data.qd) with spin acceleration
/// `betadd`; supporting are the contacts on the base whose mode is not separated.
void out_of_plane_loads(const Model& model,
                        const Data& data,
                        const std::vector<Contact>& contacts,
                        const ModeSet& modes,
                        const std::vector<ContactKinematics>& kinematics,
                        double betadd,
                        OutOfPlaneLoads& out);

}  // namespace sepdyn
