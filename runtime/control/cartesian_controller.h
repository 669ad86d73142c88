// Cartesian-space control of an underactuated arm (§4.3): the r active task coordinates x_a
// follow time-varying references through eq. (12). With a VscLaw outer law this is the VSC of
// §4.3 (surface (23), required acceleration (24) as docs/reproduction.md reads it); with a
// PidLaw it is the PID scheme of Arai et al. (1993). The passive coordinates x_p and the passive
// joints move freely; there are no brakes in this mode. On a spatial arm x_a may hold the tip's
// orientation (roll, pitch, yaw: orientation.h): its error is the error quaternion's vector part,
// its rate the tip's angular velocity (J's angular rows).
#pragma once

#include <memory>
#include <vector>

#include "runtime/control/controller.h"
#include "runtime/control/references.h"

namespace underact::control {

class CartesianController final : public Controller {
 public:
  /// `references`: x_a^d, one per active task coordinate (partition().cartesian order); `law` of
  /// size r. Throws std::invalid_argument on a size mismatch or a robot without a Cartesian law.
  CartesianController(std::unique_ptr<model::ArmModel> model, std::vector<Reference> references,
                      std::unique_ptr<AccelerationLaw> law);

  void step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept override;
  bool cartesian() const override { return true; }

 private:
  std::vector<Reference> references_;
  std::unique_ptr<AccelerationLaw> law_;
  Eigen::VectorXd x_, xd_;                   // the tip (3) and the rate J qd of eq. (7) (task_rows)
  Eigen::MatrixXd J_;                        // task_rows x n
  Eigen::VectorXd e_dot_, xdd_ref_, xdd_r_;  // r
  // The tip's orientation as x_a (spatial arms: roll, pitch, yaw, all three or none):
  int orientation_[3] = {-1, -1, -1};  // k of roll, pitch, yaw in x_a; -1: not controlled
  Eigen::MatrixXd R_;                  // 3 x 3: the tip's rotation
};

}  // namespace underact::control
