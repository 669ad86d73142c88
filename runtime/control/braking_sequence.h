// The braking sequence of §4.2 (the paper's second option): each passive joint is braked as soon
// as it is at its set-point at rest, |q~_j| < position and |qdot_j| < velocity (0.0015 rad and
// 0.001 rad/s in §5); a braked joint stays braked. Once every passive joint is braked the
// controller switches from eq. (20) to eq. (21) for all actuated joints.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace underact::control {

struct BrakeThresholds {
  double position = 0.0015;  ///< rad
  double velocity = 0.001;   ///< rad/s
};

class BrakingSequence {
 public:
  BrakingSequence(std::vector<int> passive, BrakeThresholds thresholds);

  /// Engages the brake of every passive joint that meets the thresholds at time t;
  /// q_err = q^d - q and qd of all n joints. Allocates nothing.
  void update(double t, const Eigen::Ref<const Eigen::VectorXd>& q_err,
              const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept;

  int size() const { return static_cast<int>(passive_.size()); }
  bool braked(int k) const { return braked_[k] != 0; }
  /// True when every passive joint is braked (also when there is none).
  bool all_braked() const { return braked_count_ == size(); }
  /// The instant passive joint k was braked, or NaN.
  double brake_time(int k) const { return times_[k]; }
  const std::vector<char>& states() const { return braked_; }
  const BrakeThresholds& thresholds() const { return thresholds_; }

 private:
  std::vector<int> passive_;
  BrakeThresholds thresholds_;
  std::vector<char> braked_;
  std::vector<double> times_;
  int braked_count_ = 0;
};

}  // namespace underact::control
