#include "runtime/control/braking_sequence.h"

#include <cmath>
#include <limits>

namespace underact::control {

BrakingSequence::BrakingSequence(std::vector<int> passive, BrakeThresholds thresholds)
    : passive_(std::move(passive)),
      thresholds_(thresholds),
      braked_(passive_.size(), 0),
      times_(passive_.size(), std::numeric_limits<double>::quiet_NaN()) {}

void BrakingSequence::update(double t, const Eigen::Ref<const Eigen::VectorXd>& q_err,
                             const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept {
  for (int k = 0; k < size(); ++k) {
    if (braked_[k]) continue;
    const int j = passive_[k];
    if (std::abs(q_err[j]) < thresholds_.position && std::abs(qd[j]) < thresholds_.velocity) {
      braked_[k] = 1;
      times_[k] = t;
      ++braked_count_;
    }
  }
}

}  // namespace underact::control
