// The PID outer loop of the baselines of Arai and Tachi (1991) (joint space) and Arai et al.
// (1993) (Cartesian space): the same torque laws (20) (21) (12) as the VSC, with the required
// acceleration
//
//   xdd_r = xdd_ref + K_d e_dot + K_p e + K_i int e dt,     e = x^d - x.
//
// A gain scale lambda maps (K_p, K_d, K_i) to (lambda² K_p, lambda K_d, lambda³ K_i): for the
// error dynamics e''' + K_d e'' + K_p e' + K_i e = 0 this multiplies every closed-loop pole by
// lambda, so one number sets the loop's speed (and with it the peak torque) while keeping the
// shape of the response; the peak-torque matching of the comparisons searches it
// (docs/reproduction.md).
#pragma once

#include <Eigen/Core>

#include "runtime/control/acceleration_law.h"

namespace underact::control {

struct PidGains {
  Eigen::MatrixXd kp;  ///< K_p, 1/s², r x r
  Eigen::MatrixXd kd;  ///< K_d, 1/s, r x r
  Eigen::MatrixXd ki;  ///< K_i, 1/s³, r x r
  int size() const { return static_cast<int>(kp.rows()); }
  /// (lambda² K_p, lambda K_d, lambda³ K_i).
  PidGains scaled(double lambda) const;
};

class PidLaw final : public AccelerationLaw {
 public:
  /// Throws std::invalid_argument if the matrices are not all r x r.
  explicit PidLaw(PidGains gains);
  const PidGains& gains() const { return gains_; }

  int size() const noexcept override { return gains_.size(); }
  /// Integrates e over dt (rectangle rule, e at the start of the period) and writes s = NaN.
  void required_acceleration(const VecRef& e, const VecRef& e_dot, const VecRef& xdd_ref, double dt,
                             Eigen::Ref<Eigen::VectorXd> xdd_r,
                             Eigen::Ref<Eigen::VectorXd> s) noexcept override;
  void reset() noexcept override { integral_.setZero(); }
  const Eigen::VectorXd& integral() const { return integral_; }

 private:
  PidGains gains_;
  Eigen::VectorXd integral_;
};

}  // namespace underact::control
