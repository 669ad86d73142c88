// Joint-space control of an underactuated arm (§4.2) with the braking sequence: while a passive
// joint is free, the r joints q_c follow the outer law through eq. (20); once every passive joint
// is braked, all r actuated joints q_a follow a second outer law through eq. (21) (the paper's
// second option). With VscLaw outer laws this is the VSC of §4.2 (eqs. (18) (19) (22) (20) and
// s_a = Gamma_a q~_a + q~dot_a in (21)); with PidLaw it is the computed-torque PID scheme of Arai
// and Tachi (1991).
#pragma once

#include <memory>
#include <vector>

#include "runtime/control/braking_sequence.h"
#include "runtime/control/controller.h"
#include "runtime/control/references.h"

namespace underact::control {

/// The active joints' errors q~_a once eq. (21) takes over (a revolute joint may then reach its
/// set-point the short way round):
///  - none: q~_a = q_a^d - q_a, the paper's (it unwinds every turn the joint made);
///  - every_step: q~_a wrapped into (-pi, pi] at every step (a jump of 2 pi where it crosses pi);
///  - once: at the switch, q~_a is wrapped into (-pi, pi] and the multiple of 2 pi so taken off,
///    2 pi k_i, is kept: q~_a = q_a^d - q_a - 2 pi k_a from then on (continuous).
enum class ErrorWrap { none, every_step, once };

class JointController final : public Controller {
 public:
  /// `model`: the controller's estimate; `references`: q^d of all n joints; `controlled_law` on
  /// q_c (partition().controlled order), `braked_law` on q_a (partition().actuated order), both
  /// of size r. `wrap` says what happens to the active joints' errors once eq. (21) takes over
  /// (ErrorWrap; the paper's q~ = q^d - q is not wrapped, the default). Throws
  /// std::invalid_argument on a size mismatch.
  JointController(std::unique_ptr<model::ArmModel> model, std::vector<Reference> references,
                  std::unique_ptr<AccelerationLaw> controlled_law,
                  std::unique_ptr<AccelerationLaw> braked_law, BrakeThresholds thresholds,
                  ErrorWrap wrap = ErrorWrap::none);

  void step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept override;
  bool cartesian() const override { return false; }

  const BrakingSequence& braking() const { return braking_; }
  /// false while eq. (20) is in use, true once eq. (21) is.
  bool in_braked_stage() const { return braked_stage_; }

 private:
  /// Gathers the errors, rates and reference accelerations of `joints` into e_, e_dot_, xdd_ref_.
  void gather(const std::vector<int>& joints) noexcept;

  std::vector<Reference> references_;
  std::unique_ptr<AccelerationLaw> controlled_law_, braked_law_;
  BrakingSequence braking_;
  bool braked_stage_ = false;
  ErrorWrap wrap_ = ErrorWrap::none;
  Eigen::VectorXd unwind_;  // n: ErrorWrap::once, the multiple of 2 pi taken off at the switch
  Eigen::VectorXd error_rate_, qdd_ref_;         // n
  Eigen::VectorXd e_, e_dot_, xdd_ref_, xdd_r_;  // r, gathered for the active stage
};

}  // namespace underact::control
