#pragma once
/// \file
/// Constrained forward dynamics (paper Eq. 7-8 and, with prescribed base coordinates, Eq. 9-11).
///
/// Coordinates split into dynamic ones d (the body, and any dynamic base coordinate) and
/// prescribed ones p (base coordinates whose motion beta(t) is known). With the prescribed
/// accelerations given, the dynamic accelerations and the contact forces solve
/// \f[ M_{dd}\ddot q_d = f_d + J_d^T\lambda,\quad f_d = S_d u - h_d - M_{dp}\ddot\beta \f]
/// \f[ J_d \ddot q_d + J_p \ddot\beta + \dot J\dot q = -2\alpha\dot g - \alpha^2 g \f]
/// by the Schur complement (M_dd factored once, Cholesky; no inverse is formed):
/// \f[ (J_d M_{dd}^{-1} J_d^T)\lambda = -\big(J_d M_{dd}^{-1} f_d + J_p\ddot\beta + \dot J\dot q
///     + 2\alpha\dot g + \alpha^2 g\big) \f]
/// The last two terms are Baumgarte's drift stabilisation (alpha = 0 switches it off). The forces
/// thus depend on beta, betad and betadd as well as on the state and the inputs: the reduction.
///
/// A stuck contact contributes its tangential and normal rows; a sliding one its normal row,
/// with the force acting along W = J_n - mu_k s J_t (Coulomb friction against the slip direction
/// s), so J M^-1 W^T is no longer symmetric and is solved by LU; a separated one nothing.

#include <array>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "sepdyn/contact/contact.hpp"

namespace sepdyn {

/// Outcome of a solve.
enum class SolveStatus {
  Ok,
  MassMatrixNotPositiveDefinite,  ///< M_dd is singular (a massless coordinate?)
  ConstraintsSingular,            ///< J M^-1 J^T is singular (redundant or degenerate contacts)
};

/// Workspace and results of constrained_dynamics; sized once from the model and contacts.
struct ConstrainedData {
  ConstrainedData(const Model& model, std::size_t num_contacts);

  std::vector<int> dynamic;                 ///< indices of the dynamic coordinates in q
  std::vector<int> prescribed;              ///< indices of the prescribed coordinates
  bool dynamic_first = true;                ///< dynamic is 0, 1, ..., nd - 1
  std::vector<ContactKinematics> contacts;  ///< per contact, whatever its mode

  /// The assembled system of Eq. 8: M_dd, f_d, the active rows J_d, W_d and their right-hand
  /// side. Filled when `assembled` is true: by the general path, or on request by
  /// assemble_constrained_system. The fast path (every contact stuck, small sizes) solves
  /// without storing them, as only the impact map needs them.
  bool assembled = false;
  MatrixN mass_dd;
  Eigen::LLT<MatrixN> mass_llt;
  MatrixCN jacobian;  ///< active constraint rows x dynamic coordinates
  MatrixCN
      force_directions;   ///< W: rows along which the multipliers act (= jacobian unless sliding)
  bool symmetric = true;  ///< W == J (no sliding contact)
  VectorC rhs;
  MatrixNC minv_jt;  ///< M_dd^-1 J_d^T
  MatrixC schur;     ///< J_d M_dd^-1 J_d^T
  Eigen::LLT<MatrixC> schur_llt;
  Eigen::PartialPivLU<MatrixC> schur_lu;  ///< used when a contact slides
  /// Used when a sliding contact's rows are redundant with others: a particular solution, and
  /// the rank.
  Eigen::FullPivLU<MatrixC> schur_full_lu;
  /// The forces that leave the motion unchanged (the schur's null space), for the split that
  /// follows the normal forces (schur_solve.cpp).
  Eigen::SelfAdjointEigenSolver<MatrixC> schur_eigen;
  /// Orthonormal columns spanning the schur's null space at the last redundant solve. Kept:
  /// while they still span it (S N = 0 and S + c N N' positive definite), the next symmetric
  /// solve needs no eigendecomposition (schur_solve.cpp, least_norm_symmetric).
  MatrixC null_basis;
  MatrixC shifted;  ///< S + c N N'
  Eigen::LLT<MatrixC> shifted_llt;
  bool redundant = false;     ///< the last solve took the least-norm forces
  VectorN free_force;         ///< f_d
  VectorN free_acceleration;  ///< M_dd^-1 f_d
  VectorC lambda;             ///< multipliers of the active rows
  int num_rows = 0;
  /// Per active row: 0 a stuck contact's shear, 1 a normal force, 2 a held wheel's rolling
  /// moment; and the row of its contact's normal force (filled by the assembly: what the split
  /// of redundant forces weighs).
  std::array<signed char, kMaxConstraints> row_axis{};
  std::array<int, kMaxConstraints> row_normal{};
  /// Per shear or moment row, what its share of a redundant load is weighed against, times its
  /// contact's normal force: 1 for a shear (shares follow the normal forces), c_rr R^2 for a
  /// held wheel's moment (moments over R follow the rolling resistances' bounds over R).
  std::array<double, kMaxConstraints> row_scale{};

  /// Results.
  VectorN qdd;                         ///< every coordinate's acceleration (dim n)
  std::vector<Vector2> contact_force;  ///< [shear, normal] of the base on the body, N
  /// A wheel's rolling resistance: the surface's moment on it (along the roll Jacobian), N m.
  std::vector<double> rolling_moment;
};

/// Stores the assembled system of Eq. 8 (mass_dd, free_force, jacobian, force_directions, rhs,
/// num_rows, symmetric) of the last constrained_dynamics call on `data` and `out`, with the same
/// arguments; sets out.assembled.
void assemble_constrained_system(const std::vector<Contact>& contacts,
                                 const ModeSet& modes,
                                 const Data& data,
                                 const VectorN& tau,
                                 const VectorN& qdd_prescribed,
                                 double baumgarte,
                                 ConstrainedData& out);

/// Solves for the accelerations and contact forces.
/// \param[in] tau   generalized forces of the actuators and servos (dim n)
/// \param[in] qdd_prescribed accelerations of the prescribed coordinates, stored at their indices
///                  in a vector of dim n (other entries ignored)
/// \param[in] modes mode and slip direction of each contact (Separated ones add no rows)
/// \param[in] baumgarte alpha of the drift stabilisation, 1/s (>= 0)
/// Needs forward_kinematics on `data`; computes mass_matrix and bias_forces itself.
SolveStatus constrained_dynamics(const Model& model,
                                 Data& data,
                                 const std::vector<Contact>& contacts,
                                 const ModeSet& modes,
                                 const VectorN& tau,
                                 const VectorN& qdd_prescribed,
                                 double baumgarte,
                                 ConstrainedData& out);

}  // namespace sepdyn
