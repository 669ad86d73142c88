// The torque authority of a choice of q_c (docs/coupling.md, "Torque authority"): how far the
// driving joints' torque limits can move the passive joints against gravity at one
// configuration, as the ratio of the smallest passive acceleration the limits can produce to
// the one gravity causes. Where the coupling index (coupling_index.h) is scale-free, this
// number carries the torque limits, gravity and the masses.
//
// With the accelerations of the actuated joints of q_c held at zero, the passive rows of
// eq. (5) and the driving rows of eq. (1) leave the 2p unknowns (qdd_p, qdd_d), with S = (p, d):
//
//   M_SS [qdd_p; qdd_d] + g_S = [0; tau_d]                     (q̇ = 0: b = g, gravity alone)
//   qdd_p = G tau_d - h,   G = (M_SS^-1)_pd,   h = (M_SS^-1 g_S)_p
//
// With tau_d = T u (T = diag of the driving joints' torque limits, |u| <= 1), the smallest
// passive acceleration the drive can produce in any direction is sigma_min(G T), and gravity
// asks for |h|:
//
//   a(q) = sigma_min(G T) / |h|.
//
// a >= 1 is enough for some tau_d within the limits to hold the passive joints still
// (qdd_p = 0) against gravity at q (for p = 1 it is also necessary): a < 1 means gravity wins
// there whatever the driving joints do.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace underact::coupling {

/// a(q) above. M: n x n symmetric positive definite; g: n, the gravity torques (b at q̇ = 0);
/// passive, driving: p joint indices each; limit: p, the driving joints' torque limits (> 0),
/// in the order of `driving`. +inf where gravity asks for nothing (|h| = 0) and the map is
/// regular, and where p = 0; 0 where M_SS is singular.
double torque_authority(const Eigen::MatrixXd& M, const Eigen::VectorXd& g,
                        const std::vector<int>& passive, const std::vector<int>& driving,
                        const Eigen::VectorXd& limit);

}  // namespace underact::coupling
