// Exciting trajectories for identification (`underact excite`, docs/identification.md): each
// actuated joint follows a finite Fourier series (references.h, Reference::fourier: Swevers,
// Ganseman, Tukel, De Schutter and Van Brussel 1997) whose coefficients are chosen to minimise
// the condition number of the stacked base regressor (runtime/ident/identification.h) along
// the run, within the joints' position, speed and torque limits. The passive joints are free
// (brakes released) and move by coupling alone, so the run is simulated: the actuated joints
// exactly on their series, the passive joints by the passive rows of eq. (2) with tau_p = 0
// (the collocated law of trajectory_controller.h), on the model's parameters and friction.
//
// The optimiser is deliberately simple and deterministic: `restarts` seeded random starts,
// each refined by Nelder-Mead (Nelder and Mead 1965) on the coefficients with a penalty on the
// limits; the best feasible result is kept.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "runtime/model/arm_model.h"

namespace underact::ident {

struct ExcitationOptions {
  double duration = 10.0;            ///< s: the run the condition number is taken over
  int harmonics = 4;                 ///< K per actuated joint (1 to Reference::kMaxHarmonics)
  double base_hz = 0.2;              ///< the series' base frequency f (its period 1 / f)
  std::uint64_t seed = 1;            ///< the random starts
  int restarts = 4;                  ///< random starts, each refined by Nelder-Mead
  int iterations = 200;              ///< Nelder-Mead iterations per start
  double step = 0.01;                ///< s: the RK4 step of the passive joints' simulation
  int sample_every = 2;              ///< one regressor row set every so many steps
  Eigen::VectorXd offset;            ///< dim r: each series' offset q_j0 (rad, m)
  Eigen::VectorXd passive_initial;   ///< dim p: the passive joints' initial positions (at rest)
  Eigen::VectorXd lower, upper;      ///< dim n: position limits (-inf / +inf: none)
  Eigen::VectorXd speed;             ///< dim n: |qd| limits (rad/s, m/s)
  Eigen::VectorXd torque;            ///< dim r: |tau_a| limits (N m, N)
  Eigen::VectorXd viscous, coulomb;  ///< dim n: the model's joint friction (coulomb smoothed
                                     ///< by tanh(qd / 0.01), as the plant's default)
};

struct Excitation {
  Eigen::MatrixXd a, b;     ///< r x K: the series' coefficients (rad/s, m/s)
  Eigen::VectorXd offset;   ///< dim r
  Eigen::VectorXd q0, qd0;  ///< dim n: the initial state (the series' at t = 0; passive at rest)
  double condition = 0;     ///< of the stacked base regressor along the run
  double violation = 0;     ///< the largest relative excess over a limit (0: within them all)
  /// Where that excess is: the joint (spec index; an actuated joint for a torque) and the kind
  /// of limit; -1 and none within every limit.
  int violated_joint = -1;
  enum class Limit { none, position, speed, torque } violated = Limit::none;
  Eigen::VectorXd peak_speed;    ///< dim n: max |qd| along the run
  Eigen::VectorXd peak_torque;   ///< dim r: max |tau_a|
  Eigen::VectorXd min_q, max_q;  ///< dim n: the range each joint covers
  int evaluations = 0;           ///< simulated runs
  bool feasible() const { return violation == 0; }
};

/// One run of the coefficients (a, b: r x K) with `options` (its offset, initial state, limits
/// and friction): the condition number, the peaks and the violation. `model` gives the
/// dynamics and the regressor (ArmModel::has_regressor()).
Excitation evaluate_excitation(model::ArmModel& model, const Eigen::MatrixXd& a,
                               const Eigen::MatrixXd& b, const ExcitationOptions& options);

/// The optimised exciting run. Throws std::invalid_argument for options of the wrong sizes or
/// out of range.
Excitation optimise_excitation(model::ArmModel& model, const ExcitationOptions& options);

}  // namespace underact::ident
