// The derivation stage: a robot spec's symbols → the kernels of the C ABI (docs/abi.md) as IR.
#pragma once

#include <vector>

#include "description/robot_spec.h"
#include "generator/ir.h"
#include "generator/symbols.h"

namespace underact::gen {

/// mass_matrix, bias, dynamics (M and b together), forward_dynamics (M^-1 (tau - b)) and
/// braked_forward_dynamics (eq. (21) solved for qa_dd, with the brakes' holding torques), tip,
/// jacobian, jacobian_dot_qd, joint_torque, braked_torque, where n <= 3 cartesian_torque and,
/// with `derivatives`, inverse_dynamics_derivatives and forward_dynamics_derivatives (forward
/// mode through the recursion: differentiate.h) and, with `regressor`, the regressor
/// (derive_regressor), in that order, derived by the recursive
/// formulation (docs/generator.md, "The C ABI in short", says why dynamics and both forward
/// dynamics are in the ABI; "Derivative kernels" why the derivatives are opt-in).
///
/// forward_dynamics comes in two methods (Kernel::method): "LDL^T" (of the dense M, O(n^3)) and
/// "ABA" (articulated bodies, O(n)); with ForwardDynamics::automatic both are returned, one after
/// the other, and generate() keeps the one with the shorter critical path (then fewer operations).
enum class ForwardDynamics { automatic, ldlt, aba };
std::vector<Kernel> derive_kernels(const description::RobotSpec& spec, const ModelSymbols& sym,
                                   ForwardDynamics fd = ForwardDynamics::automatic,
                                   bool derivatives = false, bool regressor = false);

/// The regressor Y(q, qd, qdd) of eq. (1) with friction as statements of B, n x P (P = n *
/// regressor_columns_per_joint, pi's layout of runtime/model/regressor.h): the inverse dynamics
/// written linear in the bodies' parameters (fresh symbols), differentiated in them forward
/// through the recursion (differentiate.h), then the joints' viscous (qd_i) and Coulomb
/// (sign qd_i) columns. With `regressor`, derive_kernels' last kernel.
ExMatrix derive_regressor(Builder& B, const ModelSymbols& sym);

/// M(q) of eq. (1) as statements of B, as the mass_matrix kernel computes it: a planar arm's in
/// link 1's frame (recursive_model.h), a spatial arm's in link frames
/// (spatial_recursive_model.h).
ExMatrix derive_mass_matrix(Builder& B, const ModelSymbols& sym);

/// Throws std::logic_error unless `kernels` are the registry's (runtime/model/kernel_registry.h)
/// for this spec, one each in its order: every kernel the arm has (cartesian_torque only with
/// the Cartesian law, the derivatives only with `derivatives`), each with the entry's inputs,
/// outputs and status. generate() checks the kernels it emits: a registry entry without a
/// derivation, or one that differs, fails there.
void check_against_registry(const description::RobotSpec& spec, const std::vector<Kernel>& kernels,
                            bool derivatives = false, bool regressor = false);

/// The mass_matrix, bias and dynamics kernels from the Lagrangian formula instead (lagrangian.h):
/// the textbook derivation, for comparing operation counts (`underact-gen --lagrangian`). It
/// swells with n; the recursive kernels are what underact emits by default.
std::vector<Kernel> derive_lagrangian_kernels(const ModelSymbols& sym);

}  // namespace underact::gen
