#pragma once
/// \file
/// Equations of motion of the whole system (bodies plus base coordinates), from the Lagrangian
///
/// \f[ L = \sum_b \tfrac12 m_b |v_b|^2 + \tfrac12 I_b \omega_b^2
///       + \tfrac12 \dot\beta^2 \Big(I_{spin} + \sum_b m_b \rho_b^2 + I_{b,vert}\Big)
///       + \sum_{k \in base} \tfrac12 I_k \dot q_k^2
///       - \sum_b m_b g\, y_b - \sum_{k \in base} \tfrac12 K_k q_k^2 \f]
///
/// where rho_b = spin_radius + x_b is the distance of body b's centre of mass from the spin axis.
/// Lagrange's equations give (paper Eq. 7) \f$ M(q)\ddot q + h(q,\dot q) = S u + J^T\lambda \f$:
/// - \f$ M = \sum_b m_b J_b^T J_b + I_b a_b a_b^T \f$ plus, on the base rows, the base inertias
///   and, on the spin row, \f$ \sum_b m_b\rho_b^2 + I_{b,vert} \f$ (the body's moment of inertia
///   about the axis, which couples back into the platform's equation);
/// - \f$ h = \sum_b J_b^T m_b (\dot J_b \dot q + g\,\hat y - \dot\beta^2 \rho_b \hat x) \f$
///   (velocity products, gravity, centrifugal force), plus \f$ 2\dot\beta \sum_b m_b \rho_b
///   \dot x_b \f$ on the spin row (the rate of change of the body's moment of inertia) and the
///   base's damping and stiffness \f$ C_k \dot q_k + K_k q_k \f$ on its rows.
///
/// Coriolis and Euler forces of the spin act normal to the plane and are carried by the planar
/// constraint. All functions need forward_kinematics() on the same Data first.

#include "sepdyn/dynamics/data.hpp"

namespace sepdyn {

/// M(q) into data.mass_matrix (n x n, symmetric positive semi-definite).
const MatrixN& mass_matrix(const Model& model, Data& data);

/// h(q, qd) into data.bias (dim n).
const VectorN& bias_forces(const Model& model, Data& data);

/// Kinetic energy in the inertial frame (including the spin and the base's own inertia), J.
double kinetic_energy(const Model& model, const Data& data);

/// Potential energy: gravity of the bodies and the base's springs, J.
double potential_energy(const Model& model, const Data& data);

/// Centre of mass of the bodies carried by the base (the base excluded), in S, m.
Vector2 centre_of_mass(const Model& model, const Data& data);

/// Velocity of that centre of mass, m/s.
Vector2 centre_of_mass_velocity(const Model& model, const Data& data);

/// Angular momentum about the spin axis, (I_spin + sum_b m_b rho_b^2 + I_b,vert) betad, kg m^2/s;
/// 0 without a spin coordinate.
double spin_angular_momentum(const Model& model, const Data& data);

/// The bodies' moment of inertia about the spin axis, sum_b m_b rho_b^2 + I_b,vert, kg m^2.
double spin_moment_of_inertia(const Model& model, const Data& data);

}  // namespace sepdyn
