// The dynamic coupling of the passive joints with the joints that drive them (§2: the paper
// assumes "enough dynamic coupling between the passive and active joints"), as one
// dimensionless number per configuration.
//
// The passive rows of eq. (5), M_pd qdd_d + M_pc qdd_c + b_p = 0, are solved for qdd_d in
// eq. (17) and again inside eq. (20): both invert M_pd (p x p, the passive rows and the driving
// columns of M). The Cartesian law (12) inverts M_p K_p instead (the passive rows of M times the
// columns of K = J_n^-1 that belong to x_p). Both are E_pᵀ M V for the passive joints' unit
// vectors E_p and a set of joint motions V (V = E_d, or V = K_p). Their smallest singular value
// has units (kg m², or kg m) and scales with the arm, so it is made dimensionless by the
// inertias on either side:
//
//   c(q) = sigma_min( M_pp^-1/2 (E_pᵀ M V) (Vᵀ M V)^-1/2 ),    0 <= c <= 1,
//
// the cosine of the largest principal angle between the passive joints' motions and the
// motions V in the kinetic-energy metric M. For the joint law and p = 1 it is
// |M_pd| / sqrt(M_pp M_dd). c = 0: some combination of the driving motions exerts no inertial
// torque on the passive joints (the matrix is singular, eq. (17) has no solution); c = 1: they
// move rigidly together. It does not depend on the units or the scale of the arm, nor on the
// scaling of the columns of V.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace underact::coupling {

/// c(M; passive, V) above. M: n x n symmetric positive definite; passive: p indices into M;
/// V: n x p. Returns 0 where Vᵀ M V is singular (V has dependent columns).
double coupling_index(const Eigen::MatrixXd& M, const std::vector<int>& passive,
                      const Eigen::MatrixXd& V);

/// The joint-space index of eqs. (17), (20): V = E_d, the unit vectors of the driving joints,
/// i.e. sigma_min(M_pp^-1/2 M_pd M_dd^-1/2). 1 where p = 0 (nothing is inverted).
double joint_coupling_index(const Eigen::MatrixXd& M, const std::vector<int>& passive,
                            const std::vector<int>& driving);

/// The admissible choices of q_c (eq. 5): every passive joint plus r - p of the actuated ones,
/// the actuated ones first and the passive ones stacked at the bottom (as §3 orders q_c), in
/// lexicographic order of the actuated subsets. Each is returned with its q_d (the other
/// actuated joints, ascending).
/// Every k-element subset of `items`, each in the order of `items`, in lexicographic order.
std::vector<std::vector<int>> subsets(const std::vector<int>& items, int k);

struct Choice {
  std::vector<int> controlled;  ///< q_c: r joint indices
  std::vector<int> driving;     ///< q_d: p joint indices
};
std::vector<Choice> admissible_choices(const std::vector<int>& actuated,
                                       const std::vector<int>& passive);

}  // namespace underact::coupling
