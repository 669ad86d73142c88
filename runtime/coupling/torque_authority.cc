// The torque authority a(q) = sigma_min(G T) / |h| of torque_authority.h.
#include "runtime/coupling/torque_authority.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <limits>

namespace underact::coupling {

double torque_authority(const Eigen::MatrixXd& M, const Eigen::VectorXd& g,
                        const std::vector<int>& passive, const std::vector<int>& driving,
                        const Eigen::VectorXd& limit) {
  const auto p = static_cast<Eigen::Index>(passive.size());
  if (p == 0) return std::numeric_limits<double>::infinity();
  // S = (passive, driving): the joints whose accelerations are free once the actuated joints of
  // q_c are held at zero acceleration.
  std::vector<int> S(passive);
  S.insert(S.end(), driving.begin(), driving.end());
  const auto m = static_cast<Eigen::Index>(S.size());
  Eigen::MatrixXd Ms(m, m);
  Eigen::VectorXd gs(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    gs[i] = g[S[i]];
    for (Eigen::Index j = 0; j < m; ++j) Ms(i, j) = M(S[i], S[j]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(Ms);
  if (llt.info() != Eigen::Success) return 0.0;
  // [G T; *] = M_SS^-1 [0; T] and h = (M_SS^-1 g_S)_p: the passive rows of eq. (5) with the
  // driving rows of eq. (1), qdd_p = G tau_d - h.
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, p + 1);
  rhs.block(p, 0, p, p) = limit.asDiagonal();
  rhs.col(p) = gs;
  const Eigen::MatrixXd x = llt.solve(rhs);
  const double achievable =
      Eigen::JacobiSVD<Eigen::MatrixXd>(x.topLeftCorner(p, p)).singularValues().minCoeff();
  const double demand = x.col(p).head(p).norm();
  if (demand == 0.0) return achievable > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return achievable / demand;
}

}  // namespace underact::coupling
