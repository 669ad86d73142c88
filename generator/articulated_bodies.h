// Forward dynamics in O(n): the articulated-body algorithm (Featherstone, "Rigid Body Dynamics
// Algorithms", 2008, Table 7.1), planar and spatial, as straight-line statements. It solves
// eq. (1), M(q) qdd + b(q, qd) = tau, for qdd without forming M. The generator chooses it or the
// LDL^T of M (torque_laws.h) per robot, by critical path (generate.cc).
//
// Planar: spatial vectors of the plane in each link's frame (origin at its joint, x along the
// link): motion (omega, vx, vy), force (n, fx, fy). Joint i's motion subspace is S = (1, 0, 0);
// the transform from link i-1's frame to link i's is a translation by l_(i-1) along x, then a
// rotation by -q_i.
//
// Spatial: Plücker vectors in each link's frame at its origin (spatial_recursive_model.h's
// frames): motion (omega, v), force (n, f); S = (a, 0) for a revolute joint about a, (0, a) for
// a prismatic one; articulated inertias as three 3 x 3 blocks [[A, B], [B^T, C]].
#pragma once

#include <vector>

#include "generator/ir.h"
#include "generator/symbols.h"

namespace underact::gen {

/// qdd = M^-1 (tau - b), with gravity as a base acceleration -g. q, qd, tau: n each.
std::vector<ex> articulated_body_forward_dynamics(Builder& B, const ParamExprs& p,
                                                  const std::vector<ex>& q,
                                                  const std::vector<ex>& qd,
                                                  const std::vector<ex>& tau);

/// The same for a spatial arm, over its joint transforms (spatial_joints()).
struct SpatialJoints;
std::vector<ex> spatial_articulated_body_forward_dynamics(Builder& B, const ParamExprs& p,
                                                          const SpatialJoints& k,
                                                          const std::vector<ex>& qd,
                                                          const std::vector<ex>& tau);

}  // namespace underact::gen
