// The variable structure law of §4: a linear sliding surface and the constant rate reaching
// law with a boundary layer, giving the required acceleration of r coordinates.
//
//   s     = Gamma e + e_dot                              eq. (13), (18), (23)
//   xdd_r = Gamma e_dot + xdd_ref + P sat(s / eps)       eq. (16), (19), (24) as read
//                                                        (docs/reproduction.md)
//
// with e = x^d - x. The boundary layer (22) as printed is garbled; sat is the standard
// saturation, component by component: s_i/eps_i inside |s_i| < eps_i, sgn(s_i) outside.
#pragma once

#include <Eigen/Core>

#include "runtime/control/acceleration_law.h"

namespace underact::control {

/// Gains of one VSC law on r coordinates; Gamma and P are r x r, eps holds r widths.
struct VscGains {
  Eigen::MatrixXd gamma;  ///< Gamma, 1/s (time constants of the surfaces)
  Eigen::MatrixXd P;      ///< P, 1/s² (reaching rate)
  Eigen::VectorXd eps;    ///< boundary layer widths, units of s (rad/s or m/s)
  int size() const { return static_cast<int>(eps.size()); }
};

/// sat(x) of the boundary layer, eq. (22) as read: x inside |x| < 1, sgn(x) outside.
inline double saturate(double x) noexcept { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

class VscLaw final : public AccelerationLaw {
 public:
  /// Throws std::invalid_argument if the sizes disagree or a width is not positive.
  explicit VscLaw(VscGains gains);
  const VscGains& gains() const { return gains_; }

  int size() const noexcept override { return gains_.size(); }
  void required_acceleration(const VecRef& e, const VecRef& e_dot, const VecRef& xdd_ref, double dt,
                             Eigen::Ref<Eigen::VectorXd> xdd_r,
                             Eigen::Ref<Eigen::VectorXd> s) noexcept override;
  void reset() noexcept override {}

 private:
  VscGains gains_;
  Eigen::VectorXd sat_;  // sat(s / eps)
};

}  // namespace underact::control
