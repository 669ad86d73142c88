// The controller concept of the simulator and the real-time executive: once per control period
// it reads the measured state and writes the actuator torques tau_a (dim r, spec order), the
// active sliding surface (dim r), the brake commands of the passive joints (dim p) and its
// tracking error. The concrete controllers (joint_controller.h, cartesian_controller.h) own an
// estimated model (ArmModel via make_model) and all their scratch space; step() allocates
// nothing and does no I/O.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "runtime/control/acceleration_law.h"
#include "runtime/model/arm_model.h"

namespace underact::control {

class Controller {
 public:
  virtual ~Controller() = default;

  /// One control step at time t with the measured q, qd (dim n); dt is the control period.
  virtual void step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept = 0;

  /// The torques of the last step (dim r, spec order of the actuated joints).
  const Eigen::VectorXd& tau() const { return tau_; }
  /// The sliding surface of the last step (dim r), NaN for a law without one (PID).
  const Eigen::VectorXd& surface() const { return s_; }
  /// Brake commands of the passive joints (dim p, spec order): true = engage.
  const std::vector<char>& brakes() const { return brakes_; }
  /// The error reference - measurement of the last step: q~ (dim n) in joint space, x~_a
  /// (dim r, order of the partition's x_a) in Cartesian space.
  const Eigen::VectorXd& error() const { return error_; }
  /// The reference at the last step, in the same coordinates as error().
  const Eigen::VectorXd& reference() const { return reference_; }
  /// 1 when the torque law reported a singular matrix at the last step (tau was zero).
  int status() const { return status_; }
  /// Steps whose torque law was singular, since construction.
  long singular_steps() const { return singular_steps_; }
  /// True for a controller in Cartesian space.
  virtual bool cartesian() const = 0;
  /// The model the controller uses (estimated parameters).
  const model::ArmModel& model() const { return *model_; }

 protected:
  Controller(std::unique_ptr<model::ArmModel> model, int error_size)
      : model_(std::move(model)),
        tau_(Eigen::VectorXd::Zero(model_->partition().r())),
        s_(Eigen::VectorXd::Zero(model_->partition().r())),
        brakes_(model_->partition().p(), 0),
        error_(Eigen::VectorXd::Zero(error_size)),
        reference_(Eigen::VectorXd::Zero(error_size)) {}
  void record_status(int status) noexcept {
    status_ = status;
    if (status != 0) ++singular_steps_;
  }

  std::unique_ptr<model::ArmModel> model_;
  Eigen::VectorXd tau_, s_;
  std::vector<char> brakes_;
  Eigen::VectorXd error_, reference_;
  int status_ = 0;
  long singular_steps_ = 0;
};

}  // namespace underact::control
