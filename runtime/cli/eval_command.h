// `underact eval SPEC --q a,b,... --qd a,b,... [--qc-dd ...] [--qa-dd ...] [--xa-dd ...]
// [--backend numeric|generated]` (docs/cli.md): prints M, b, the tip x, J and Jdot*qd, and the
// torques and statuses of the three laws (20), (21), (12) at those accelerations, as JSON.
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>

#include "runtime/model/arm_model.h"

namespace underact::cli {

/// Everything `eval` prints, for one state.
struct EvalResult {
  Eigen::MatrixXd M;        ///< n x n, eq. (1)
  Eigen::VectorXd b;        ///< n, eq. (1)
  Eigen::Vector3d x;        ///< tip: planar (x, y, phi), spatial its position (x, y, z)
  bool spatial = false;     ///< a spatial arm: R is set, J and Jdot_qd have 6 rows
  Eigen::Matrix3d R;        ///< spatial: the tip frame's rotation in the base frame
  Eigen::MatrixXd J;        ///< m x n, eq. (7): m = 3 planar, 6 spatial (linear, angular)
  Eigen::VectorXd Jdot_qd;  ///< m, eq. (8)
  /// One torque law's result: tau_a (r, spec order of the actuated joints) and its status.
  struct Law {
    Eigen::VectorXd tau;
    int status = 0;
  };
  Law joint, braked;  ///< eq. (20) at qc_dd, eq. (21) at qa_dd
  bool has_cartesian = false;
  Law cartesian;  ///< eq. (12) at xa_dd, where the robot has the law
};

/// The laws' accelerations (dim r each): q_c's (partition().controlled order), q_a's
/// (partition().actuated order), x_a's (partition().cartesian order).
struct EvalAccelerations {
  Eigen::VectorXd qc_dd, qa_dd, xa_dd;
};

EvalResult evaluate(model::ArmModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                    const EvalAccelerations& acc);

/// The JSON object of docs/cli.md, "underact eval", on one line.
void write_eval_json(std::ostream& out, const EvalResult& r);

struct EvalOptions {
  std::string spec_path;
  std::string q, qd;
  std::string qc_dd, qa_dd, xa_dd;  ///< r values each; empty: zeros
  std::string backend;  ///< "numeric", "generated", or empty: generated where compiled in
};

/// Runs the command; throws description::SpecError or UsageError on bad input.
void run_eval(const EvalOptions& options, std::ostream& out);

}  // namespace underact::cli
