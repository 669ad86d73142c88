#include "runtime/control/joint_controller.h"

#include <cmath>
#include <stdexcept>

#include "description/units.h"

namespace underact::control {

JointController::JointController(std::unique_ptr<model::ArmModel> model,
                                 std::vector<Reference> references,
                                 std::unique_ptr<AccelerationLaw> controlled_law,
                                 std::unique_ptr<AccelerationLaw> braked_law,
                                 BrakeThresholds thresholds, ErrorWrap wrap)
    : Controller(std::move(model), 0),
      references_(std::move(references)),
      controlled_law_(std::move(controlled_law)),
      braked_law_(std::move(braked_law)),
      braking_(model_->partition().passive, thresholds),
      wrap_(wrap) {
  const int n = model_->dof(), r = model_->partition().r();
  if (static_cast<int>(references_.size()) != n)
    throw std::invalid_argument("JointController: one reference per joint is needed");
  if (controlled_law_->size() != r || braked_law_->size() != r)
    throw std::invalid_argument("JointController: the outer laws must have size r");
  error_ = reference_ = error_rate_ = qdd_ref_ = unwind_ = Eigen::VectorXd::Zero(n);
  e_ = e_dot_ = xdd_ref_ = xdd_r_ = Eigen::VectorXd::Zero(r);
}

void JointController::gather(const std::vector<int>& joints) noexcept {
  for (int k = 0; k < static_cast<int>(joints.size()); ++k) {
    const int j = joints[k];
    e_[k] = error_[j];
    e_dot_[k] = error_rate_[j];
    xdd_ref_[k] = qdd_ref_[j];
  }
}

void JointController::step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept {
  const model::Partition& part = model_->partition();
  const int n = model_->dof();
  for (int i = 0; i < n; ++i) {
    const ReferenceSample d = references_[i].evaluate(t);
    reference_[i] = d.value;
    error_[i] = d.value - q[i];  // q~ = q^d - q
    error_rate_[i] = d.rate - qd[i];
    qdd_ref_[i] = d.acceleration;
  }
  braking_.update(t, error_, qd);
  for (int k = 0; k < braking_.size(); ++k) brakes_[k] = braking_.braked(k);

  if (!braking_.all_braked()) {
    // q_c: eq. (18) and (19) through the outer law, then eq. (20).
    gather(part.controlled);
    controlled_law_->required_acceleration(e_, e_dot_, xdd_ref_, dt, xdd_r_, s_);
    record_status(model_->joint_torque(q, qd, xdd_r_, tau_));  // eq. (20)
    return;
  }
  if (!braked_stage_) {  // every passive joint has just been braked: switch to eq. (21)
    braked_stage_ = true;
    braked_law_->reset();
    if (wrap_ == ErrorWrap::once)  // 2 pi k_j, taken off q~_j from now on
      for (int j : part.actuated) unwind_[j] = error_[j] - std::remainder(error_[j], 2.0 * kPi);
  }
  if (wrap_ == ErrorWrap::every_step)  // the short way round: q~ in (-pi, pi]
    for (int j : part.actuated) error_[j] = std::remainder(error_[j], 2.0 * kPi);
  if (wrap_ == ErrorWrap::once)
    for (int j : part.actuated) error_[j] -= unwind_[j];
  gather(part.actuated);  // s_a = Gamma_a q~_a + q~dot_a (§4.2, after (21))
  braked_law_->required_acceleration(e_, e_dot_, xdd_ref_, dt, xdd_r_, s_);
  record_status(model_->braked_torque(q, qd, xdd_r_, tau_));  // eq. (21)
}

}  // namespace underact::control
