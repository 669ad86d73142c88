// The outer loop of every controller here: from the error of r controlled coordinates (joint
// angles or task coordinates) to their required acceleration, which a torque law (12) (20) (21)
// then turns into actuator torques. The VSC (vsc.h) and the PID baselines (pid.h) are the two
// laws; one interface lets one joint-space and one Cartesian controller serve both.
#pragma once

#include <Eigen/Core>

namespace underact::control {

using VecRef = Eigen::Ref<const Eigen::VectorXd>;

class AccelerationLaw {
 public:
  virtual ~AccelerationLaw() = default;
  /// r, the number of coordinates.
  virtual int size() const noexcept = 0;
  /// The required acceleration xdd_r (dim r) from the error e = x^d - x, its rate e_dot and the
  /// reference's acceleration xdd_ref; `dt` is the control period (for integral terms). Writes the
  /// sliding surface to s (dim r), or NaN where the law has none. Allocates nothing.
  virtual void required_acceleration(const VecRef& e, const VecRef& e_dot, const VecRef& xdd_ref,
                                     double dt, Eigen::Ref<Eigen::VectorXd> xdd_r,
                                     Eigen::Ref<Eigen::VectorXd> s) noexcept = 0;
  /// Forgets any internal state (an integral).
  virtual void reset() noexcept = 0;
};

}  // namespace underact::control
