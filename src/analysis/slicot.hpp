#pragma once
// The SLICOT routines sepdyn uses (Riccati and Lyapunov equations), behind Eigen interfaces.
// SLICOT is Fortran 77: column-major arrays (Eigen's default), arguments by reference, and
// gfortran's hidden length arguments for the CHARACTER ones.

#include <Eigen/Core>

namespace sepdyn::slicot {

/// SB02MD (Laub's Schur method): X with Q + A'X + XA - XGX = 0, the stabilising solution.
/// Returns SLICOT's INFO (0: solved; 4: fewer than n stable Hamiltonian eigenvalues; 5: the
/// final linear system is singular) and the closed loop's eigenvalues.
int care(const Eigen::MatrixXd& A,
         const Eigen::MatrixXd& G,
         const Eigen::MatrixXd& Q,
         Eigen::MatrixXd& X,
         Eigen::VectorXcd& closed_loop);

/// SB03MD (Bartels-Stewart): X with A'X + XA = scale C. Returns INFO (0: solved; n + 1: A and
/// -A have (nearly) common eigenvalues, the solution was perturbed) and `scale` (<= 1).
int lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, Eigen::MatrixXd& X, double& scale);

}  // namespace sepdyn::slicot
