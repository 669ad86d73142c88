// Identification of an arm's base parameters from its own logs (docs/identification.md,
// "Identifying from logs"): tau = Y(q, qd, qdd) pi (regressor.h), reduced to the base parameters
// (coupling/base_parameters.h), solved by weighted least squares over the samples of one or
// more logs of `underact simulate` (trajectory.csv) or `underact uarm`.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/coupling/base_parameters.h"
#include "runtime/io/csv.h"
#include "runtime/model/arm_model.h"

namespace underact::ident {

/// A log that cannot be identified from: a missing column, too few samples, a time column
/// that is not uniform, an excitation that leaves base parameters undetermined. what() names
/// the file and the column or the parameters.
class IdentificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One log's samples, in the spec's joint order.
struct LogSamples {
  std::string file;
  double dt = 0;      ///< the sample period, s
  Eigen::VectorXd t;  ///< samples: each sample's time, s
  /// The first sample of each uniform piece, from 0: a log of `underact uarm` on the real clock
  /// misses a release of the arm's task now and then (its t steps by a whole number of periods
  /// there); each piece is filtered and differentiated alone.
  std::vector<Eigen::Index> pieces{0};
  std::int64_t missed = 0;  ///< the samples absent at the pieces' gaps
  Eigen::MatrixXd q;        ///< samples x n
  Eigen::MatrixXd qd;       ///< samples x n; empty where the log has positions only
  Eigen::MatrixXd tau;      ///< samples x n: the actuated joints' torques, zero on the passive
  /// samples x n: 1 where a passive joint's brake is engaged (the log's brake_ columns), else 0
  Eigen::MatrixXd braked;
};

/// The columns of a log for `spec`: t; each joint's position (its name); qdot_NAME where there
/// (else the positions are differentiated); per actuated joint applied_NAME where there (what
/// `underact uarm` logs the actuators applied), else tau_NAME; brake_NAME per passive joint where
/// there (else free). A row's torque is the one held over the period after it: tau_NAME's
/// (the command of the row's state), or the next row's applied_NAME (what the actuators report
/// at the start of a cycle was held over the period before it), so a piece's last row goes
/// with applied_. t must rise by one period from row to row, or by a whole number of them where
/// samples were missed (the log is cut there into pieces); a last, shorter interval is dropped
/// (a run's final row). Throws IdentificationError naming the file, the row and the column.
LogSamples log_samples(const io::CsvTable& log, const description::RobotSpec& spec);
/// Every column log_samples may read for `spec` (t, the positions, qdot_, applied_, tau_ and
/// brake_ columns): the ones io::read_csv must find finite; a log's others (a PID's NaN
/// surfaces) are not read.
std::vector<std::string> log_columns_read(const description::RobotSpec& spec);

/// The zero-phase filter: a second-order Butterworth low-pass (cutoff `cutoff_hz`, bilinear
/// transform with pre-warping) run forward, then backward over each column of x, each pass
/// started at rest at its first sample's value. Its phase is zero and its gain the
/// Butterworth's squared, |H(f)|^2 = 1 / (1 + (f / f_c)^4): -6 dB at the cutoff. In place.
void zero_phase_lowpass(Eigen::Ref<Eigen::MatrixXd> x, double dt, double cutoff_hz);

struct IdentificationOptions {
  double cutoff_hz = 20.0;  ///< the zero-phase filter's cutoff; <= 0: no filtering
  /// Joint i's row of a sample is dropped where |qd_i| is below this (rad/s, m/s): there the
  /// plant's friction is smoothed and has its breakaway peak, which f = fv qd + fc sign(qd) does
  /// not model.
  double min_speed = 0.05;
};

/// The rows the samples give: per sample (the filter's edges dropped), one row per joint of
/// Y_b (the base columns) and its torque; a braked passive joint's row dropped, a free passive
/// joint's kept with torque 0.
struct IdentificationRows {
  Eigen::MatrixXd W;       ///< rows x base parameters
  Eigen::VectorXd tau;     ///< rows
  std::vector<int> joint;  ///< rows: the joint of each row
  int samples = 0, braked_rows = 0, slow_rows = 0;
  int short_samples = 0;  ///< samples of pieces too short for the filter's edges, left out
};

/// The rows of `logs` for the base parameters `base` with the arm's regressor (ArmModel::
/// regressor of `model`: the geometry and gravity are the model's). Filters (zero-phase) the
/// positions, the logged velocities and the torques, differentiates by central differences
/// (the velocities where the log has none, then the accelerations) and averages the torques of
/// the two periods each acceleration spans (each is held over its period), piece by piece of
/// each log; a piece too short for the filter's edges is left out (short_samples) where its log
/// has others. Throws IdentificationError for a log with too few samples, or values so large
/// that the rows overflow.
IdentificationRows identification_rows(model::ArmModel& model, const coupling::BaseParameters& base,
                                       const std::vector<LogSamples>& logs,
                                       const IdentificationOptions& options);

/// A log's torques beside the ones base parameters predict, per sample the rows would take (the
/// filter's edges dropped; the slow and braked ones kept, as a time series).
struct TorquePrediction {
  Eigen::VectorXd t;          ///< samples: the log's time, s
  Eigen::MatrixXd logged;     ///< samples x n: the log's torques, as logged
  Eigen::MatrixXd predicted;  ///< samples x n: Y_b pi_b at the filtered, differentiated states
};

/// The torques `estimate` (the base parameters `base`) predicts on `log`: the states filtered
/// and differentiated as identification_rows does with `options`, Y_b(q, qd, qdd) pi_b per
/// sample. Throws IdentificationError as identification_rows does.
TorquePrediction predicted_torques(model::ArmModel& model, const coupling::BaseParameters& base,
                                   const Eigen::VectorXd& estimate, const LogSamples& log,
                                   const IdentificationOptions& options);

/// The base parameters of `model`'s structure: its regressor at 4 P / n random states (q in
/// [-pi, pi), qd in [-2, 2), qdd in [-5, 5), coupling::ConfigurationSampler's kDefaultSeed:
/// the states underact-gen --stats takes), stacked, reduced by coupling::base_parameters with
/// regressor_priority.
coupling::BaseParameters model_base_parameters(model::ArmModel& model);

struct Identification {
  coupling::BaseParameters base;
  std::vector<std::string> names;  ///< the base parameters' text, "zz1 + 0.0676 m2"
  Eigen::VectorXd estimate;        ///< the base parameters, weighted least squares
  Eigen::VectorXd deviation;       ///< their standard deviations
  Eigen::VectorXd prior;           ///< the base parameters of the model's own parameters
  double condition = 0;            ///< of the weighted base regressor (2-norm)
  int samples = 0, rows = 0, braked_rows = 0, slow_rows = 0;
  int short_samples = 0;  ///< samples of pieces between missed samples too short to filter
  /// The relative torque error of `estimate` on the validation log, ||tau_a - Y_b pi_b|| /
  /// ||tau_a|| over its actuated rows; NaN without one.
  double validation_error = 0;
};

/// Identifies the base parameters from `logs`: weighted least squares, each joint's rows
/// weighted by the inverse of its residuals' standard deviation in an ordinary least-squares
/// fit first (so joints of different torque scales count alike), standard deviations from
/// the weighted residual, sigma^2 (W^T W)^-1. With `validation`, its relative torque error.
/// Throws IdentificationError where the rows leave base parameters undetermined (naming them)
/// or are fewer than twice the base parameters. `prior_viscous` and `prior_coulomb` (dim n)
/// complete the model's parameters for Identification::prior.
Identification identify(model::ArmModel& model, const std::vector<LogSamples>& logs,
                        const LogSamples* validation, const IdentificationOptions& options,
                        const Eigen::VectorXd& prior_viscous, const Eigen::VectorXd& prior_coulomb);

/// The arm as its logs ran it (a log records no gravity): `spec` with `gravity` (m/s² in the
/// base frame: two values for a planar arm, three for a spatial one) in place of its own, or
/// `spec` itself where `gravity` is empty. std::invalid_argument on a wrong count ("expected 2
/// values for the planar arm 'uarm2', got 3") or a value that is not finite.
description::RobotSpec spec_under_gravity(const description::RobotSpec& spec,
                                          const std::vector<double>& gravity);

/// The spec's viscous and Coulomb friction per joint: the prior that completes the model's
/// parameters in identify() (the command's and Python's alike).
std::pair<Eigen::VectorXd, Eigen::VectorXd> spec_friction(const description::RobotSpec& spec);

}  // namespace underact::ident
