#include "slicot.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

extern "C" {
void sb02md_(const char* dico,
             const char* hinv,
             const char* uplo,
             const char* scal,
             const char* sort,
             const int* n,
             double* a,
             const int* lda,
             double* g,
             const int* ldg,
             double* q,
             const int* ldq,
             double* rcond,
             double* wr,
             double* wi,
             double* s,
             const int* lds,
             double* u,
             const int* ldu,
             int* iwork,
             double* dwork,
             const int* ldwork,
             int* bwork,
             int* info,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t);
void sb03md_(const char* dico,
             const char* job,
             const char* fact,
             const char* trana,
             const int* n,
             double* a,
             const int* lda,
             double* u,
             const int* ldu,
             double* c,
             const int* ldc,
             double* scale,
             double* sep,
             double* ferr,
             double* wr,
             double* wi,
             int* iwork,
             double* dwork,
             const int* ldwork,
             int* info,
             std::size_t,
             std::size_t,
             std::size_t,
             std::size_t);
}

namespace sepdyn::slicot {

int care(const Eigen::MatrixXd& A,
         const Eigen::MatrixXd& G,
         const Eigen::MatrixXd& Q,
         Eigen::MatrixXd& X,
         Eigen::VectorXcd& closed_loop) {
  const int n = static_cast<int>(A.rows()), n2 = 2 * std::max(n, 1);
  Eigen::MatrixXd a = A, g = G;
  X = Q;
  double rcond = 0.0;
  std::vector<double> wr(static_cast<std::size_t>(n2)), wi(wr.size());
  Eigen::MatrixXd s(n2, n2), u(n2, n2);
  const int ldwork = std::max(2, 6 * n) + 64 * n;  // the minimum 6n, and room for blocking
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(n2)), bwork(static_cast<std::size_t>(n2));
  const int ld = std::max(n, 1);
  int info = 0;
  sb02md_("C", "D", "U", "G", "S", &n, a.data(), &ld, g.data(), &ld, X.data(), &ld, &rcond,
          wr.data(), wi.data(), s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1);
  closed_loop.resize(n);
  for (int i = 0; i < n; ++i)
    closed_loop[i] = {wr[static_cast<std::size_t>(i)], wi[static_cast<std::size_t>(i)]};
  return info;
}

int lyapunov(const Eigen::MatrixXd& A,
             const Eigen::MatrixXd& C,
             Eigen::MatrixXd& X,
             double& scale) {
  const int n = static_cast<int>(A.rows()), ld = std::max(n, 1);
  Eigen::MatrixXd a = A, u(ld, ld);
  X = C;
  double sep = 0.0, ferr = 0.0;
  std::vector<double> wr(static_cast<std::size_t>(ld)), wi(wr.size());
  std::vector<int> iwork(static_cast<std::size_t>(ld * ld));
  const int ldwork = std::max(1, 2 * n * n + 3 * n) + 64 * n;  // the minimum max(n^2, 3n)
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  int info = 0;
  scale = 1.0;
  sb03md_("C", "X", "N", "N", &n, a.data(), &ld, u.data(), &ld, X.data(), &ld, &scale, &sep, &ferr,
          wr.data(), wi.data(), iwork.data(), dwork.data(), &ldwork, &info, 1, 1, 1, 1);
  return info;
}

}  // namespace sepdyn::slicot
