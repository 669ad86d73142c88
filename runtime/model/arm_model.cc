#include "runtime/model/arm_model.h"

#include <fmt/format.h>

#include <stdexcept>

#include "runtime/model/numeric_model.h"
#include "runtime/model/small_solve.h"
#include "runtime/model/torque_laws.h"

namespace underact {

namespace {

class NumericArmModel final : public ArmModel {
 public:
  NumericArmModel(Partition part, Params params)
      : ArmModel(std::move(part), std::move(params)), laws_(partition_) {}

  const char* backend() const override { return "numeric"; }

  void mass_matrix(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) override {
    underact::mass_matrix(params_, laws_.model, q, M);
  }
  void bias(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> b) override {
    underact::bias(params_, laws_.model, q, qd, b);
  }
  void forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                        Eigen::Ref<Eigen::VectorXd> qdd) override {
    TorqueLawData& d = laws_;
    underact::mass_matrix(params_, d.model, q, d.M);
    underact::bias(params_, d.model, q, qd, d.b);
    qdd = tau - d.b;
    cholesky_solve_in_place(d.M, qdd);  // M is positive definite
  }
  void braked_forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                               Eigen::Ref<Eigen::VectorXd> qa_dd,
                               Eigen::Ref<Eigen::VectorXd> hold) override {
    TorqueLawData& d = laws_;
    const Partition& part = partition_;
    d.qd_locked = qd;
    for (int j : part.passive) d.qd_locked[j] = 0.0;
    underact::mass_matrix(params_, d.model, q, d.M);
    underact::bias(params_, d.model, q, d.qd_locked, d.b);
    for (int i = 0; i < part.r(); ++i) {
      qa_dd[i] = tau[part.actuated[i]] - d.b[part.actuated[i]];
      for (int j = 0; j < part.r(); ++j) d.A_aa(i, j) = d.M(part.actuated[i], part.actuated[j]);
    }
    cholesky_solve_in_place(d.A_aa, qa_dd);  // M_aa is positive definite
    for (int k = 0; k < part.p(); ++k) {
      const int j = part.passive[k];
      double s = d.b[j] - tau[j];
      for (int i = 0; i < part.r(); ++i) s += d.M(j, part.actuated[i]) * qa_dd[i];
      hold[k] = s;
    }
  }
  void tip(const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) override {
    underact::tip(params_, laws_.model, q, x);
  }
  void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) override {
    underact::jacobian(params_, laws_.model, q, J);
  }
  void jacobian_dot_qd(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> a) override {
    underact::jacobian_dot_qd(params_, laws_.model, q, qd, a);
  }
  int joint_torque(const VecRef& q, const VecRef& qd, const VecRef& qc_dd,
                   Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return underact::joint_torque(params_, partition_, laws_, q, qd, qc_dd, tau_a);
  }
  int braked_torque(const VecRef& q, const VecRef& qd, const VecRef& qa_dd,
                    Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return underact::braked_torque(params_, partition_, laws_, q, qd, qa_dd, tau_a);
  }
  int cartesian_torque(const VecRef& q, const VecRef& qd, const VecRef& xa_dd,
                       Eigen::Ref<Eigen::VectorXd> tau_a) override {
    if (!partition_.has_cartesian())
      throw std::logic_error("cartesian_torque: this robot has no Cartesian law (n > 3)");
    return underact::cartesian_torque(params_, partition_, laws_, q, qd, xa_dd, tau_a);
  }

 private:
  TorqueLawData laws_;
};

}  // namespace

void check_axes(const description::RobotSpec& spec, const Params& params) {
  for (int i = 0; i < spec.dof() && i < params.dof(); ++i)
    if (params.axis.size() != params.dof() || params.axis[i] != spec.joints[i].axis)
      throw std::invalid_argument(
          fmt::format("the parameters' axis signs are not the spec's (joint '{}' has axis {})",
                      spec.joints[i].name, spec.joints[i].axis));
}

std::unique_ptr<ArmModel> make_numeric_model(const description::RobotSpec& spec,
                                             const Params& params) {
  if (params.dof() != spec.dof())
    throw std::invalid_argument(fmt::format("parameters for {} joints given to a {}-joint spec",
                                            params.dof(), spec.dof()));
  check_axes(spec, params);
  return std::make_unique<NumericArmModel>(Partition::from_spec(spec), params);
}

}  // namespace underact
