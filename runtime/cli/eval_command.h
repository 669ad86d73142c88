// `underact eval SPEC --q a,b,... --qd a,b,... [--backend numeric|generated]` (design §6):
// prints M, b, the tip x, J and Jdot*qd as JSON with 17 significant digits.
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
  Eigen::Vector3d x;        ///< tip (x, y, phi)
  Eigen::MatrixXd J;        ///< 3 x n, eq. (7)
  Eigen::Vector3d Jdot_qd;  ///< 3
};

EvalResult evaluate(ArmModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

/// The JSON object of design §6, on one line.
void write_eval_json(std::ostream& out, const EvalResult& r);

struct EvalOptions {
  std::string spec_path;
  std::string q, qd;
  std::string backend;  ///< "numeric", "generated", or empty: generated where compiled in
};

/// Runs the command; throws spec::SpecError or UsageError on bad input.
void run_eval(const EvalOptions& options, std::ostream& out);

}  // namespace underact::cli
