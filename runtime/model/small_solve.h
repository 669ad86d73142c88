// Solving small dense systems in place, with the singularity test that the generated kernels
// use too (description/singular_tolerance.h): a k x k matrix A is singular when |det A| <= 1e-12
// s^k, s a scale the caller gives (the size of the entries A came from). Gaussian elimination with
// partial pivoting; det A is the product of the pivots. Allocation-free.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "description/singular_tolerance.h"

namespace underact::model {

/// Solves A X = B for X, overwriting B with X and destroying A (k x k, B k x m).
/// Returns false, leaving B unspecified, if A is singular relative to `scale`.
template <typename MatA, typename MatB>
bool solve_in_place(MatA& A, MatB& B, double scale) {
  const Eigen::Index k = A.rows();
  double det = 1.0;
  for (Eigen::Index c = 0; c < k; ++c) {
    Eigen::Index piv = c;
    for (Eigen::Index i = c + 1; i < k; ++i)
      if (std::abs(A(i, c)) > std::abs(A(piv, c))) piv = i;
    det *= A(piv, c);
    if (A(piv, c) == 0.0) return false;
    if (piv != c) {
      A.row(c).swap(A.row(piv));
      B.row(c).swap(B.row(piv));
    }
    for (Eigen::Index i = c + 1; i < k; ++i) {
      const double f = A(i, c) / A(c, c);
      A.row(i).tail(k - c - 1) -= f * A.row(c).tail(k - c - 1);
      B.row(i) -= f * B.row(c);
    }
  }
  if (!(std::abs(det) > kSingularTolerance * std::pow(scale, static_cast<double>(k)))) return false;
  for (Eigen::Index c = k - 1; c >= 0; --c) {
    B.row(c) /= A(c, c);
    for (Eigen::Index i = 0; i < c; ++i) B.row(i) -= A(i, c) * B.row(c);
  }
  return true;
}

/// Solves A x = b for a symmetric positive definite A (k x k, lower triangle read) by Cholesky,
/// overwriting A with its factor and b with x. Returns false if A is not positive definite.
/// Cheaper than solve_in_place for mass matrices. Allocation-free.
template <typename MatA, typename VecB>
bool cholesky_solve_in_place(MatA& A, VecB& b) {
  const Eigen::Index k = A.rows();
  for (Eigen::Index j = 0; j < k; ++j) {
    double d = A(j, j);
    for (Eigen::Index m = 0; m < j; ++m) d -= A(j, m) * A(j, m);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d);
    A(j, j) = l;
    for (Eigen::Index i = j + 1; i < k; ++i) {
      double s = A(i, j);
      for (Eigen::Index m = 0; m < j; ++m) s -= A(i, m) * A(j, m);
      A(i, j) = s / l;
    }
  }
  for (Eigen::Index i = 0; i < k; ++i) {  // L y = b
    double s = b(i, 0);
    for (Eigen::Index m = 0; m < i; ++m) s -= A(i, m) * b(m, 0);
    b(i, 0) = s / A(i, i);
  }
  for (Eigen::Index i = k - 1; i >= 0; --i) {  // L^T x = y
    double s = b(i, 0);
    for (Eigen::Index m = i + 1; m < k; ++m) s -= A(m, i) * b(m, 0);
    b(i, 0) = s / A(i, i);
  }
  return true;
}

}  // namespace underact::model
