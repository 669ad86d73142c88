// Disturbances of the plant that the controllers do not know: a constant joint torque, a
// sinusoidal joint torque, and (applied to the plant's gravity when it is built) a tilt of the
// plane of motion, such as the slightly tilted table of the experiments (§6).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "description/units.h"

namespace underact::sim {

struct Disturbance {
  Eigen::VectorXd constant;        ///< N·m per joint (dim n)
  Eigen::VectorXd sine_amplitude;  ///< N·m per joint (dim n)
  double sine_period = 1.0;        ///< s
  double sine_phase = 0.0;         ///< rad

  /// The disturbance torque at time t: constant + amplitude sin(2 pi t / period + phase).
  void torque(double t, Eigen::Ref<Eigen::VectorXd> d) const noexcept {
    if (sine_amplitude.isZero(0.0))
      d = constant;
    else
      d = constant + std::sin(2.0 * kPi * t / sine_period + sine_phase) * sine_amplitude;
  }

  /// No disturbance at any time (every constant and amplitude zero).
  bool is_zero() const noexcept { return constant.isZero(0.0) && sine_amplitude.isZero(0.0); }

  static Disturbance none(int n) {
    return {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), 1.0, 0.0};
  }
};

/// The in-plane gravity of a plane tilted by `angle` (rad) about an in-plane axis, the fall
/// line pointing along `direction` (rad from the base x axis): g sin(angle) along it, added to
/// the in-plane gravity the robot already has.
inline Eigen::Vector2d tilted_gravity(const Eigen::Vector2d& g, double angle, double direction,
                                      double g0 = 9.81) {
  return g + g0 * std::sin(angle) * Eigen::Vector2d(std::cos(direction), std::sin(direction));
}

}  // namespace underact::sim
