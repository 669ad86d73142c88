#include "runtime/cli/eval_command.h"

#include <fmt/format.h>

#include "runtime/cli/cli_error.h"
#include "runtime/io/json.h"
#include "spec/robot_spec.h"

namespace underact::cli {

EvalResult evaluate(ArmModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = m.dof();
  EvalResult r{Eigen::MatrixXd(n, n), Eigen::VectorXd(n), {}, Eigen::MatrixXd(3, n), {}};
  m.mass_matrix(q, r.M);
  m.bias(q, qd, r.b);
  m.tip(q, r.x);
  m.jacobian(q, r.J);
  m.jacobian_dot_qd(q, qd, r.Jdot_qd);
  return r;
}

void write_eval_json(std::ostream& out, const EvalResult& r) {
  io::Json j;
  j["M"] = io::matrix(r.M);
  j["b"] = io::vector(r.b);
  j["x"] = io::vector(r.x);
  j["J"] = io::matrix(r.J);
  j["Jdot_qd"] = io::vector(r.Jdot_qd);
  out << io::dump(j, -1) << '\n';
}

void run_eval(const EvalOptions& o, std::ostream& out) {
  const spec::RobotSpec spec = spec::load_robot_spec(o.spec_path);
  const int n = spec.dof();
  const std::vector<double> q = parse_number_list("--q", o.q, n);
  const std::vector<double> qd = parse_number_list("--qd", o.qd, n);
  const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
  const Eigen::VectorXd qdv = Eigen::Map<const Eigen::VectorXd>(qd.data(), n);
  Backend backend = Backend::best;
  if (o.backend == "numeric")
    backend = Backend::numeric;
  else if (o.backend == "generated")
    backend = Backend::generated;
  else if (!o.backend.empty())
    throw UsageError(
        fmt::format("--backend: '{}' is not a backend (numeric or generated)", o.backend));
  std::unique_ptr<ArmModel> model;
  try {
    model = make_model(spec, Params::from_spec(spec), backend);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--backend: {}", e.what()));
  }
  write_eval_json(out, evaluate(*model, qv, qdv));
}

}  // namespace underact::cli
