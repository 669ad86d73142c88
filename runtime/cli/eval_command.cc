#include "runtime/cli/eval_command.h"

#include <fmt/format.h>

#include "runtime/cli/cli_error.h"
#include "runtime/model/numeric_model.h"
#include "runtime/report/json.h"
#include "spec/robot_spec.h"

namespace underact::cli {

EvalResult eval_numeric(const Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = p.dof();
  NumericData d(n);
  EvalResult r{Eigen::MatrixXd(n, n), Eigen::VectorXd(n), {}, Eigen::MatrixXd(3, n), {}};
  mass_matrix(p, d, q, r.M);
  bias(p, d, q, qd, r.b);
  tip(p, d, q, r.x);
  jacobian(p, d, q, r.J);
  jacobian_dot_qd(p, d, q, qd, r.Jdot_qd);
  return r;
}

void write_eval_json(std::ostream& out, const EvalResult& r) {
  out << fmt::format(R"({{"M":{},"b":{},"x":{},"J":{},"Jdot_qd":{}}})", json::matrix(r.M),
                     json::vector(r.b), json::vector(r.x), json::matrix(r.J),
                     json::vector(r.Jdot_qd))
      << '\n';
}

void run_eval(const EvalOptions& o, std::ostream& out) {
  const spec::RobotSpec spec = spec::load_robot_spec(o.spec_path);
  const int n = spec.dof();
  const std::vector<double> q = parse_number_list("--q", o.q, n);
  const std::vector<double> qd = parse_number_list("--qd", o.qd, n);
  const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
  const Eigen::VectorXd qdv = Eigen::Map<const Eigen::VectorXd>(qd.data(), n);
  const Params p = Params::from_spec(spec);
  if (o.backend == "generated")
    throw UsageError(fmt::format(
        "--backend: no generated kernels are compiled in for robot '{}'", spec.name));
  if (!o.backend.empty() && o.backend != "numeric")
    throw UsageError(
        fmt::format("--backend: '{}' is not a backend (numeric or generated)", o.backend));
  write_eval_json(out, eval_numeric(p, qv, qdv));
}

}  // namespace underact::cli
