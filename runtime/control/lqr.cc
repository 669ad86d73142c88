#include "runtime/control/lqr.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace underact::control {

LqrSolution discrete_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const auto n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m || m == 0)
    throw std::invalid_argument("discrete_lqr: A n x n, B n x m, Q n x n and R m x m (m > 0)");
  const Eigen::LLT<Eigen::MatrixXd> r_llt(R);
  if (r_llt.info() != Eigen::Success)
    throw std::invalid_argument("discrete_lqr: R must be symmetric positive definite");

  // The structure-preserving doubling algorithm (Chu, Fan, Lin and Wang, 2004): with
  // A_0 = A, G_0 = B R^-1 B', H_0 = Q and W_k = I + G_k H_k,
  //   A_(k+1) = A_k W_k^-1 A_k,  G_(k+1) = G_k + A_k W_k^-1 G_k A_k',
  //   H_(k+1) = H_k + A_k' H_k W_k^-1 A_k,
  // H_k converges quadratically to P when (A, B) is stabilisable and (A, Q) detectable.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = A, Gk = B * r_llt.solve(B.transpose()), Hk = Q;
  Gk = 0.5 * (Gk + Gk.transpose());
  LqrSolution s;
  bool converged = false;
  for (s.iterations = 1; s.iterations <= 100; ++s.iterations) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WA = W.solve(Ak), WG = W.solve(Gk);
    const Eigen::MatrixXd H1 = Hk + Ak.transpose() * Hk * WA;
    Gk = Gk + Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    const double change = (H1 - Hk).cwiseAbs().maxCoeff();
    Hk = 0.5 * (H1 + H1.transpose());
    if (!Hk.allFinite()) break;
    if (change <= 1e-13 * std::max(1.0, Hk.cwiseAbs().maxCoeff())) {
      converged = true;
      break;
    }
  }
  if (!converged)
    throw std::runtime_error(
        "LQR: the Riccati equation's doubling did not converge in 100 steps: (A, B) is not "
        "stabilisable or (A, Q) not detectable");
  s.P = Hk;
  const Eigen::MatrixXd S = R + B.transpose() * s.P * B;
  s.K = S.ldlt().solve(B.transpose() * s.P * A);
  const Eigen::MatrixXd lhs = A.transpose() * s.P * A - A.transpose() * s.P * B * s.K + Q;
  s.residual = (lhs - s.P).cwiseAbs().maxCoeff() / std::max(1.0, s.P.cwiseAbs().maxCoeff());
  s.closed_loop_radius = (A - B * s.K).eigenvalues().cwiseAbs().maxCoeff();
  if (!(s.closed_loop_radius < 1))
    throw std::runtime_error(
        "LQR: the gain does not stabilise the linearisation (closed-loop spectral radius " +
        std::to_string(s.closed_loop_radius) + "): (A, Q) is not detectable");
  return s;
}

}  // namespace underact::control
