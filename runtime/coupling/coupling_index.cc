#include "runtime/coupling/coupling_index.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>

namespace underact::coupling {

double coupling_index(const Eigen::MatrixXd& M, const std::vector<int>& passive,
                      const Eigen::MatrixXd& V) {
  const int n = static_cast<int>(M.rows()), p = static_cast<int>(passive.size());
  if (p == 0) return 1.0;
  Eigen::MatrixXd Ep = Eigen::MatrixXd::Zero(n, p);
  for (int k = 0; k < p; ++k) Ep(passive[k], k) = 1.0;
  // M_pp = L Lᵀ and Vᵀ M V = R Rᵀ: L^-1 X R^-T = Q1 M_pp^-1/2 X (VᵀMV)^-1/2 Q2 with Q1, Q2
  // orthogonal, so it has the same singular values.
  const Eigen::LLT<Eigen::MatrixXd> L(Ep.transpose() * M * Ep);
  const Eigen::LLT<Eigen::MatrixXd> R(V.transpose() * M * V);
  if (L.info() != Eigen::Success || R.info() != Eigen::Success) return 0.0;
  Eigen::MatrixXd X = Ep.transpose() * M * V;
  L.matrixL().solveInPlace(X);
  Eigen::MatrixXd C = X.transpose();  // Xᵀ R^-T, transposed: R^-1 Xᵀ
  R.matrixL().solveInPlace(C);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
  const double s = svd.singularValues().minCoeff();
  return std::clamp(s, 0.0, 1.0);
}

double joint_coupling_index(const Eigen::MatrixXd& M, const std::vector<int>& passive,
                            const std::vector<int>& driving) {
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(M.rows(), static_cast<Eigen::Index>(driving.size()));
  for (std::size_t k = 0; k < driving.size(); ++k)
    V(driving[k], static_cast<Eigen::Index>(k)) = 1.0;
  return coupling_index(M, passive, V);
}

std::vector<std::vector<int>> subsets(const std::vector<int>& items, int k) {
  const int m = static_cast<int>(items.size());
  std::vector<std::vector<int>> out;
  if (k < 0 || k > m) return out;
  // A selection mask, from 1...10...0 down in lexicographic order.
  std::vector<char> pick(m, 0);
  std::fill(pick.begin(), pick.begin() + k, 1);
  do {
    std::vector<int> s;
    for (int i = 0; i < m; ++i)
      if (pick[i]) s.push_back(items[i]);
    out.push_back(std::move(s));
  } while (std::prev_permutation(pick.begin(), pick.end()));
  return out;
}

std::vector<Choice> admissible_choices(const std::vector<int>& actuated,
                                       const std::vector<int>& passive) {
  const int r = static_cast<int>(actuated.size()), p = static_cast<int>(passive.size());
  std::vector<Choice> out;
  for (std::vector<int>& chosen : subsets(actuated, r - p)) {
    Choice c;
    for (int a : actuated)
      if (std::find(chosen.begin(), chosen.end(), a) == chosen.end()) c.driving.push_back(a);
    c.controlled = std::move(chosen);
    c.controlled.insert(c.controlled.end(), passive.begin(), passive.end());
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace underact::coupling
