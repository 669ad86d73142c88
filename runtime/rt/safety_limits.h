// The joint limits the arm module enforces on every measurement: a position outside
// [lower_i, upper_i] or a speed above velocity_i trips the safety gate (safety_gate.h).
#pragma once

#include <Eigen/Core>

namespace underact::rt {

struct SafetyLimits {
  Eigen::VectorXd lower, upper;  ///< rad (dim n)
  Eigen::VectorXd velocity;      ///< rad/s (dim n), |qdot_i| limit
};

}  // namespace underact::rt
