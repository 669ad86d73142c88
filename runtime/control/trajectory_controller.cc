#include "runtime/control/trajectory_controller.h"

#include <stdexcept>

#include "runtime/model/small_solve.h"

namespace underact::control {

int collocated_torque(const model::Partition& part, const Eigen::MatrixXd& M,
                      const Eigen::VectorXd& b, const VecRef& qa_dd, Eigen::MatrixXd& Mpp,
                      Eigen::VectorXd& qp_dd, Eigen::Ref<Eigen::VectorXd> tau_a) noexcept {
  const int r = part.r(), p = part.p();
  // qp_dd = -M_pp^-1 (M_pa qa_dd + b_p): the passive rows of eq. (2) with tau_p = 0.
  for (int i = 0; i < p; ++i) {
    const int pi = part.passive[i];
    double s = b[pi];
    for (int k = 0; k < r; ++k) s += M(pi, part.actuated[k]) * qa_dd[k];
    qp_dd[i] = -s;
    for (int j = 0; j < p; ++j) Mpp(i, j) = M(pi, part.passive[j]);
  }
  if (p > 0 && !model::cholesky_solve_in_place(Mpp, qp_dd)) {
    tau_a.setZero();
    return 1;
  }
  // tau_a = M_aa qa_dd + M_ap qp_dd + b_a: the actuated rows.
  for (int i = 0; i < r; ++i) {
    const int ai = part.actuated[i];
    double s = b[ai];
    for (int k = 0; k < r; ++k) s += M(ai, part.actuated[k]) * qa_dd[k];
    for (int j = 0; j < p; ++j) s += M(ai, part.passive[j]) * qp_dd[j];
    tau_a[i] = s;
  }
  return 0;
}

TrajectoryController::TrajectoryController(std::unique_ptr<model::ArmModel> model,
                                           std::vector<Reference> references, PidGains gains)
    : Controller(std::move(model), 0), references_(std::move(references)), law_(std::move(gains)) {
  const int n = model_->dof(), r = model_->partition().r(), p = model_->partition().p();
  if (static_cast<int>(references_.size()) != r)
    throw std::invalid_argument("TrajectoryController: one reference per actuated joint is needed");
  if (law_.size() != r)
    throw std::invalid_argument("TrajectoryController: the outer law must have size r");
  error_ = reference_ = b_ = Eigen::VectorXd::Zero(n);
  M_ = Eigen::MatrixXd::Zero(n, n);
  Mpp_ = Eigen::MatrixXd::Zero(p, p);
  e_ = e_dot_ = xdd_ref_ = qa_dd_ = Eigen::VectorXd::Zero(r);
  qp_dd_ = Eigen::VectorXd::Zero(p);
}

void TrajectoryController::step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept {
  const model::Partition& part = model_->partition();
  for (int i = 0; i < part.p(); ++i) {  // free, no reference
    reference_[part.passive[i]] = q[part.passive[i]];
    error_[part.passive[i]] = 0.0;
  }
  for (int k = 0; k < part.r(); ++k) {
    const int j = part.actuated[k];
    const ReferenceSample d = references_[k].evaluate(t);
    reference_[j] = d.value;
    error_[j] = e_[k] = d.value - q[j];
    e_dot_[k] = d.rate - qd[j];
    xdd_ref_[k] = d.acceleration;
  }
  law_.required_acceleration(e_, e_dot_, xdd_ref_, dt, qa_dd_, s_);
  model_->dynamics(q, qd, M_, b_);
  record_status(collocated_torque(part, M_, b_, qa_dd_, Mpp_, qp_dd_, tau_));
}

}  // namespace underact::control
