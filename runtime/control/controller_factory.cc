#include "runtime/control/controller_factory.h"

#include <stdexcept>

#include "runtime/control/orientation.h"

namespace underact::control {

const char* controller_name(ControllerType t) {
  switch (t) {
    case ControllerType::joint_vsc:
      return "joint_vsc";
    case ControllerType::joint_pid:
      return "joint_pid";
    case ControllerType::cartesian_vsc:
      return "cartesian_vsc";
    case ControllerType::cartesian_pid:
      return "cartesian_pid";
    case ControllerType::lqr:
      return "lqr";
    case ControllerType::trajectory:
      return "trajectory";
  }
  return "?";
}

namespace {

/// The outer law: the VSC's (18)(19) / (23)(24), or the PID's with the gain scale.
std::unique_ptr<AccelerationLaw> make_law(const ControllerSpec& c, bool braked, double gain_scale) {
  if (c.pid_law())
    return std::make_unique<PidLaw>((braked ? c.pid_braked : c.pid).scaled(gain_scale));
  return std::make_unique<VscLaw>(braked ? c.vsc_braked : c.vsc);
}

}  // namespace

std::unique_ptr<JointController> make_joint_controller(const ControllerSpec& c,
                                                       std::unique_ptr<model::ArmModel> model,
                                                       const Eigen::VectorXd& q0,
                                                       double gain_scale) {
  if (!c.braking())
    throw std::invalid_argument(std::string("a joint-space controller was asked of a ") +
                                controller_name(c.type));
  std::vector<Reference> refs = c.references;
  for (int i = 0; i < static_cast<int>(refs.size()) && i < q0.size(); ++i) refs[i].anchor(q0[i]);
  return std::make_unique<JointController>(
      std::move(model), std::move(refs), make_law(c, false, gain_scale),
      make_law(c, true, gain_scale), c.brake, c.wrap_after_brake);
}

std::unique_ptr<CartesianController> make_cartesian_controller(
    const ControllerSpec& c, std::unique_ptr<model::ArmModel> model, const Eigen::VectorXd& q0,
    double gain_scale) {
  if (!c.cartesian())
    throw std::invalid_argument(std::string("a Cartesian controller was asked of a ") +
                                controller_name(c.type));
  // The tip depends on the link lengths only, which the uncertainty delta leaves as they are, so
  // the controller's own model gives the true initial pose.
  Eigen::VectorXd x0(6);  // the tip's position, and a spatial arm's rpy (orientation.h)
  model->tip(q0, x0.head(3));
  const std::vector<int>& coords = model->partition().cartesian;
  if (model->partition().spatial) {
    Eigen::MatrixXd R0(3, 3);
    model->tip_rotation(q0, R0);
    x0.tail(3) = rpy_of(R0);
  }
  std::vector<Reference> refs = c.references;
  for (int k = 0; k < static_cast<int>(refs.size()) && k < static_cast<int>(coords.size()); ++k)
    refs[k].anchor(x0[coords[k]]);
  return std::make_unique<CartesianController>(std::move(model), std::move(refs),
                                               make_law(c, false, gain_scale));
}

std::unique_ptr<LqrController> make_lqr_controller(const ControllerSpec& c,
                                                   std::unique_ptr<model::ArmModel> model) {
  if (c.type != ControllerType::lqr)
    throw std::invalid_argument(std::string("an LQR was asked of a ") + controller_name(c.type));
  Eigen::VectorXd setpoint(static_cast<Eigen::Index>(c.references.size()));
  for (std::size_t i = 0; i < c.references.size(); ++i)
    setpoint[static_cast<Eigen::Index>(i)] = c.references[i].evaluate(0.0).value;
  return std::make_unique<LqrController>(std::move(model), setpoint, c.lqr, c.period);
}

std::unique_ptr<TrajectoryController> make_trajectory_controller(
    const ControllerSpec& c, std::unique_ptr<model::ArmModel> model, const Eigen::VectorXd& q0) {
  if (c.type != ControllerType::trajectory)
    throw std::invalid_argument(std::string("a trajectory tracker was asked of a ") +
                                controller_name(c.type));
  const std::vector<int>& act = model->partition().actuated;
  std::vector<Reference> refs = c.references;
  for (int k = 0; k < static_cast<int>(refs.size()) && k < static_cast<int>(act.size()); ++k)
    if (act[k] < q0.size()) refs[k].anchor(q0[act[k]]);
  return std::make_unique<TrajectoryController>(std::move(model), std::move(refs), c.pid);
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& c,
                                            std::unique_ptr<model::ArmModel> model,
                                            const Eigen::VectorXd& q0, double gain_scale) {
  if (c.cartesian()) return make_cartesian_controller(c, std::move(model), q0, gain_scale);
  if (c.type == ControllerType::lqr) return make_lqr_controller(c, std::move(model));
  if (c.type == ControllerType::trajectory)
    return make_trajectory_controller(c, std::move(model), q0);
  return make_joint_controller(c, std::move(model), q0, gain_scale);
}

}  // namespace underact::control
