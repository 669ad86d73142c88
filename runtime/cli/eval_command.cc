#include "runtime/cli/eval_command.h"

#include <fmt/format.h>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/io/json.h"

namespace underact::cli {

EvalResult evaluate(model::ArmModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                    const EvalAccelerations& acc) {
  const int n = m.dof(), r_ = m.partition().r();
  EvalResult r;
  r.M.resize(n, n);
  r.b.resize(n);
  r.J.resize(m.task_rows(), n);
  r.Jdot_qd.resize(m.task_rows());
  m.mass_matrix(q, r.M);
  m.bias(q, qd, r.b);
  m.tip(q, r.x);
  r.spatial = m.partition().spatial;
  if (r.spatial) m.tip_rotation(q, r.R);
  m.jacobian(q, r.J);
  m.jacobian_dot_qd(q, qd, r.Jdot_qd);
  for (EvalResult::Law* law : {&r.joint, &r.braked, &r.cartesian}) law->tau.setZero(r_);
  r.joint.status = m.joint_torque(q, qd, acc.qc_dd, r.joint.tau);     // eq. (20)
  r.braked.status = m.braked_torque(q, qd, acc.qa_dd, r.braked.tau);  // eq. (21)
  r.has_cartesian = m.partition().has_cartesian();
  if (r.has_cartesian)
    r.cartesian.status = m.cartesian_torque(q, qd, acc.xa_dd, r.cartesian.tau);  // eq. (12)
  return r;
}

void write_eval_json(std::ostream& out, const EvalResult& r) {
  io::Json j;
  j["M"] = io::matrix(r.M);
  j["b"] = io::vector(r.b);
  j["x"] = io::vector(r.x);
  if (r.spatial) j["R"] = io::matrix(r.R);
  j["J"] = io::matrix(r.J);
  j["Jdot_qd"] = io::vector(r.Jdot_qd);
  auto law = [](const EvalResult::Law& l) {
    io::Json o;
    o["tau"] = io::vector(l.tau);
    o["status"] = l.status;
    return o;
  };
  j["joint_torque"] = law(r.joint);
  j["braked_torque"] = law(r.braked);
  j["cartesian_torque"] = r.has_cartesian ? law(r.cartesian) : io::Json(nullptr);
  out << io::dump(j, -1) << '\n';
}

void run_eval(const EvalOptions& o, std::ostream& out) {
  const description::RobotSpec spec = description::load_robot_description(o.spec_path);
  const int n = spec.dof();
  const std::vector<double> q = parse_number_list("--q", o.q, n);
  const std::vector<double> qd = parse_number_list("--qd", o.qd, n);
  const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
  const Eigen::VectorXd qdv = Eigen::Map<const Eigen::VectorXd>(qd.data(), n);
  const int r = spec.actuated_count();
  auto accelerations = [&](const char* flag, const std::string& text) {
    if (text.empty()) return Eigen::VectorXd::Zero(r).eval();
    const std::vector<double> v = parse_number_list(flag, text, r);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), r).eval();
  };
  EvalAccelerations acc{accelerations("--qc-dd", o.qc_dd), accelerations("--qa-dd", o.qa_dd),
                        accelerations("--xa-dd", o.xa_dd)};
  if (!o.xa_dd.empty() && !spec.has_cartesian())
    throw UsageError(
        fmt::format("--xa-dd: robot '{}' has no Cartesian law (n = {} > 3)", spec.name, n));
  const model::Backend backend = parse_backend(o.backend);
  std::unique_ptr<model::ArmModel> model;
  try {
    model = model::make_model(spec, model::Params::from_spec(spec), backend);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--backend: {}", e.what()));
  }
  write_eval_json(out, evaluate(*model, qv, qdv, acc));
}

}  // namespace underact::cli
