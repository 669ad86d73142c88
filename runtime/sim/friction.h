// Joint friction of the plant (the controllers do not know it, §5): viscous plus Coulomb, the
// Coulomb part smoothed near zero velocity so that the dynamics stay Lipschitz for RK4:
//
//   f_i(qdot_i) = viscous_i qdot_i + coulomb_i tanh(qdot_i / v_s)
//
// v_s (smoothing, rad/s) is the velocity at which the Coulomb term reaches tanh(1) = 76 % of
// its full value. f opposes the motion: M qddot + b = tau - f.
#pragma once

#include <cmath>
#include <vector>

namespace underact::sim {

struct JointFriction {
  double viscous = 0.0;  ///< N·m·s/rad
  double coulomb = 0.0;  ///< N·m
};

struct FrictionModel {
  std::vector<JointFriction> joints;  ///< one per joint (dim n)
  double smoothing = 0.01;            ///< v_s, rad/s

  /// f_i(qdot_i), N·m.
  double torque(int i, double qdot) const noexcept {
    const JointFriction& f = joints[i];
    return f.coulomb == 0.0 ? f.viscous * qdot
                            : f.viscous * qdot + f.coulomb * std::tanh(qdot / smoothing);
  }
};

}  // namespace underact::sim
