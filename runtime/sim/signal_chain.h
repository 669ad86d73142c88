// The signal chain between the plant and the controller, imperfect where a scenario says so
// (docs/scenario.md, `measurement` and `actuation`): what the controller reads of the plant's
// state (encoder quantisation, Gaussian noise on the measured positions and velocities, a delay
// of whole control periods) and what the actuators make of its commanded torques (a first-order
// response with factor k, Gaussian noise). Every part is off by default, and off it copies its
// input exactly, so a run without these keys is the run it always was. The noise is seeded
// (random.h): the same seed, the same run. Sized at construction; a step allocates nothing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace underact::sim {

/// What the controller reads (the scenario's `measurement` block), per joint in SI units.
struct MeasurementConfig {
  Eigen::VectorXd count_step;      ///< rad per encoder count per joint (0: not quantised), dim n
  Eigen::VectorXd position_sigma;  ///< rad (m for a prismatic joint), dim n
  Eigen::VectorXd velocity_sigma;  ///< rad/s (m/s), dim n
  int delay_periods = 0;           ///< the controller reads the state of so many periods ago
  std::uint64_t seed = 1;
  /// Off for an arm of n joints: no quantisation, no noise, no delay.
  static MeasurementConfig none(int n);
  /// Whether any part is on.
  bool active() const;
};

/// What the actuators do with the commanded torques (the scenario's `actuation` block).
struct ActuationConfig {
  double torque_noise = 0.0;  ///< sigma, N·m, on each applied torque
  double response_k = 1.0;    ///< tau_k = tau_(k-1) + k (tau_des - tau_(k-1)); 1: none
  std::uint64_t seed = 1;
  /// Whether any part is on.
  bool active() const { return torque_noise != 0.0 || response_k != 1.0; }
};

/// The sensor side: the true state in, the state the controller reads out.
class Measurement {
 public:
  /// For an arm of `n` joints; throws std::invalid_argument on bad sizes or values.
  Measurement(MeasurementConfig config, int n);
  /// Back to the start of a run: the generator reseeded, the delay line emptied.
  void reset();
  /// One control instant: samples (q, qd) (quantised, with noise) into the delay line and gives
  /// the sample of `delay_periods` instants ago (the first sample while fewer have been taken).
  /// Allocates nothing.
  void measure(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> q_read,
               Eigen::Ref<Eigen::VectorXd> qd_read) noexcept;
  const MeasurementConfig& config() const { return config_; }

 private:
  MeasurementConfig config_;
  std::mt19937_64 rng_;
  Eigen::MatrixXd line_;  // 2n x (delay + 1): the samples, a ring
  long taken_ = 0;        // samples taken since reset
};

/// The actuator side: the commanded torques in, the torques handed to the plant (which then
/// saturates them) out.
class Actuation {
 public:
  /// For `r` actuated joints; throws std::invalid_argument on a bad value.
  Actuation(ActuationConfig config, int r);
  /// Back to the start of a run: the generator reseeded, the actuators at zero torque.
  void reset();
  /// tau = tau_prev + k (tau_des - tau_prev) (exactly tau_des for k = 1), kept as the next
  /// tau_prev, plus Gaussian noise. Allocates nothing.
  void apply(const Eigen::Ref<const Eigen::VectorXd>& tau_des,
             Eigen::Ref<Eigen::VectorXd> tau) noexcept;
  const ActuationConfig& config() const { return config_; }

 private:
  ActuationConfig config_;
  std::mt19937_64 rng_;
  Eigen::VectorXd prev_;  // r: the response's state
};

}  // namespace underact::sim
