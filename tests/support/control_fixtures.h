// The project's robots (robots/*.yaml) and outer-law gains for the controller tests: models of
// a robot with its spec's parameters, VSC and PID gains of any size with off-diagonal terms (so
// that a coordinate taken in the wrong order changes the result), and the gathering of a
// vector's entries in a partition's order.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/control/pid.h"
#include "runtime/control/references.h"
#include "runtime/control/vsc.h"
#include "runtime/model/arm_model.h"

namespace underact::testing {

/// The control period of the controller tests (the paper's 1 ms).
inline constexpr double kDt = 1e-3;

#ifdef UNDERACT_SOURCE_DIR
/// robots/<name>.yaml.
inline description::RobotSpec robot_spec(const std::string& name) {
  return description::load_robot_spec(std::string(UNDERACT_SOURCE_DIR "/robots/") + name + ".yaml");
}
#endif

/// A model of `spec` with its own parameters (the generated backend where compiled in).
inline std::unique_ptr<model::ArmModel> spec_model(const description::RobotSpec& spec) {
  return model::make_model(spec, model::Params::from_spec(spec));
}

#ifdef UNDERACT_SOURCE_DIR
/// A robot of robots/ and a model of it, the witness of a controller's expectations.
struct TestRobot {
  explicit TestRobot(const std::string& name)
      : spec(robot_spec(name)), model(spec_model(spec)), n(spec.dof()), r(spec.actuated_count()) {}
  const model::Partition& partition() const { return model->partition(); }
  description::RobotSpec spec;
  std::unique_ptr<model::ArmModel> model;
  int n, r;
};
#endif

/// `count` sines of amplitude `amplitude` with different offsets, periods and phases (non-zero
/// rates and accelerations), not anchored.
inline std::vector<control::Reference> moving_references(int count, double amplitude) {
  std::vector<control::Reference> refs;
  for (int k = 0; k < count; ++k)
    refs.push_back(
        control::Reference::sine(0.2 + 0.1 * k, amplitude, 1.0 + 0.5 * k, 0.3 * k, false));
  return refs;
}

/// Constant references at q^d.
inline std::vector<control::Reference> setpoints(const Eigen::VectorXd& q_d) {
  std::vector<control::Reference> refs;
  for (int i = 0; i < q_d.size(); ++i) refs.push_back(control::Reference::constant(q_d[i]));
  return refs;
}

/// `diagonal` I + `coupling` on the first superdiagonal, r x r.
inline Eigen::MatrixXd coupled(int r, double diagonal, double coupling) {
  Eigen::MatrixXd m = diagonal * Eigen::MatrixXd::Identity(r, r);
  for (int i = 0; i + 1 < r; ++i) m(i, i + 1) = coupling;
  return m;
}

/// VSC gains on r coordinates: Gamma = gamma I (+ coupling), P = P I (+ coupling), widths eps.
inline control::VscGains vsc_gains(int r, double gamma, double P, double eps) {
  return {coupled(r, gamma, 0.1 * gamma), coupled(r, P, 0.1 * P),
          Eigen::VectorXd::Constant(r, eps)};
}

/// PID gains on r coordinates, each with a coupling term.
inline control::PidGains pid_gains(int r, double kp, double kd, double ki) {
  return {coupled(r, kp, 0.1 * kp), coupled(r, kd, 0.1 * kd), coupled(r, ki, 0.1 * ki)};
}

/// (v[indices[0]], v[indices[1]], ...).
inline Eigen::VectorXd gather(const Eigen::VectorXd& v, const std::vector<int>& indices) {
  Eigen::VectorXd out(static_cast<int>(indices.size()));
  for (int k = 0; k < out.size(); ++k) out[k] = v[indices[k]];
  return out;
}

}  // namespace underact::testing
