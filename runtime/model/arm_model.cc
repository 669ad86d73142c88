#include "runtime/model/arm_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>

#include "runtime/model/numeric_model.h"
#include "runtime/model/regressor.h"
#include "runtime/model/small_solve.h"
#include "runtime/model/torque_laws.h"

namespace underact::model {

ArmModel::ArmModel(Partition part, Params params)
    : partition_(std::move(part)), params_(std::move(params)) {
  const int n = partition_.n, r = partition_.r(), p = partition_.p();
  std::size_t state = 0;
  for (const KernelInfo& k : kKernels) {
    auto& shapes = shapes_[static_cast<std::size_t>(k.id)];
    const int inputs = array_count(k.inputs), outputs = array_count(k.outputs);
    std::size_t size = 0;
    for (int i = 0; i < inputs + outputs; ++i) {
      const ArrayShape s = model::array_shape(
          array_name(i < inputs ? k.inputs : k.outputs, i < inputs ? i : i - inputs), n, r, p,
          partition_.spatial);
      shapes[static_cast<std::size_t>(i)] = s;
      size += static_cast<std::size_t>(s.size());
      if (s.cols > 0) matrix_size_ = std::max(matrix_size_, static_cast<std::size_t>(s.size()));
    }
    state = std::max(state, size);
  }
  state_.resize(state);
  matrices_.resize(matrix_size_ * kMaxKernelOutputs);
}

template <class R, class... A>
int ArmModel::call_method(R (ArmModel::*f)(A...), KernelId k, const double* const* in,
                          double* const* out) {
  using Args = std::tuple<A...>;
  constexpr std::size_t inputs = (std::size_t{0} + ... + std::is_same_v<A, const VecRef&>);
  const auto& shapes = shapes_[static_cast<std::size_t>(k)];
  // Argument i: a view of input i, of output i - inputs, or of that output's column-major
  // region (copied out row-major after the call).
  auto arg = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    using T = std::tuple_element_t<i, Args>;
    const ArrayShape s = shapes[i];
    if constexpr (std::is_same_v<T, const VecRef&>) {
      return Eigen::Map<const Eigen::VectorXd>(in[i], s.rows);
    } else if constexpr (std::is_same_v<T, Eigen::Ref<Eigen::VectorXd>>) {
      return Eigen::Map<Eigen::VectorXd>(out[i - inputs], s.rows);
    } else {
      static_assert(std::is_same_v<T, Eigen::Ref<Eigen::MatrixXd>>, "an argument of no kind");
      return Eigen::Map<Eigen::MatrixXd>(matrices_.data() + (i - inputs) * matrix_size_, s.rows,
                                         s.cols);
    }
  };
  auto call = [&]<std::size_t... I>(std::index_sequence<I...>) {
    if constexpr (std::is_void_v<R>) {
      (this->*f)(arg(std::integral_constant<std::size_t, I>{})...);
      return 0;
    } else {
      return (this->*f)(arg(std::integral_constant<std::size_t, I>{})...);
    }
  };
  const int status = call(std::index_sequence_for<A...>{});
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (std::size_t i = inputs; i < sizeof...(A); ++i)
    if (shapes[i].cols > 0)
      Eigen::Map<RowMajor>(out[i - inputs], shapes[i].rows, shapes[i].cols) =
          Eigen::Map<const Eigen::MatrixXd>(matrices_.data() + (i - inputs) * matrix_size_,
                                            shapes[i].rows, shapes[i].cols);
  return status;
}

int ArmModel::evaluate(KernelId k, const double* const* in, double* const* out) {
  switch (k) {
#define UNDERACT_EVALUATE(NAME, ...) \
  case KernelId::NAME:               \
    return call_method(&ArmModel::NAME, k, in, out);
    UNDERACT_KERNELS(UNDERACT_EVALUATE)
#undef UNDERACT_EVALUATE
  }
  throw std::logic_error("evaluate: not a kernel of the registry");
}

int ArmModel::evaluate_batch(KernelId k, int count, const double* const* in, double* const* out,
                             int* status) {
  const KernelInfo& info = kernel_info(k);
  const int inputs = array_count(info.inputs), outputs = array_count(info.outputs);
  const auto& shapes = shapes_[static_cast<std::size_t>(k)];
  std::array<double*, kMaxKernelInputs> x{};
  std::array<double*, kMaxKernelOutputs> y{};
  double* region = state_.data();
  for (int i = 0; i < inputs + outputs; ++i) {
    if (i < inputs)
      x[static_cast<std::size_t>(i)] = region;
    else
      y[static_cast<std::size_t>(i - inputs)] = region;
    region += shapes[static_cast<std::size_t>(i)].size();
  }
  int failed = 0;
  for (int j = 0; j < count; ++j) {  // state j: gathered, evaluated, scattered
    for (int i = 0; i < inputs; ++i)
      for (int e = 0, m = shapes[static_cast<std::size_t>(i)].size(); e < m; ++e)
        x[static_cast<std::size_t>(i)][e] = in[i][static_cast<std::ptrdiff_t>(e) * count + j];
    const int s = evaluate(k, x.data(), y.data());
    for (int i = 0; i < outputs; ++i)
      for (int e = 0, m = shapes[static_cast<std::size_t>(inputs + i)].size(); e < m; ++e)
        out[i][static_cast<std::ptrdiff_t>(e) * count + j] = y[static_cast<std::size_t>(i)][e];
    if (info.status) {
      status[j] = s;
      failed += s;
    }
  }
  return failed;
}

namespace {

class NumericArmModel final : public ArmModel {
 public:
  NumericArmModel(Partition part, Params params)
      : ArmModel(std::move(part), std::move(params)), laws_(partition_), regressor_(params_) {}

  const char* backend() const override { return "numeric"; }

  void mass_matrix(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) override {
    model::mass_matrix(params_, laws_.model, q, M);
  }
  void bias(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> b) override {
    model::bias(params_, laws_.model, q, qd, b);
  }
  void forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                        Eigen::Ref<Eigen::VectorXd> qdd) override {
    TorqueLawData& d = laws_;
    model::mass_matrix(params_, d.model, q, d.M);
    model::bias(params_, d.model, q, qd, d.b);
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
    model::mass_matrix(params_, d.model, q, d.M);
    model::bias(params_, d.model, q, d.qd_locked, d.b);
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
    model::tip(params_, laws_.model, q, x);
  }
  void tip_rotation(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> R) override {
    model::tip_rotation(params_, laws_.model, q, R);
  }
  void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) override {
    model::jacobian(params_, laws_.model, q, J);
  }
  void jacobian_dot_qd(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> a) override {
    model::jacobian_dot_qd(params_, laws_.model, q, qd, a);
  }
  int joint_torque(const VecRef& q, const VecRef& qd, const VecRef& qc_dd,
                   Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return model::joint_torque(params_, partition_, laws_, q, qd, qc_dd, tau_a);
  }
  int braked_torque(const VecRef& q, const VecRef& qd, const VecRef& qa_dd,
                    Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return model::braked_torque(params_, partition_, laws_, q, qd, qa_dd, tau_a);
  }
  int cartesian_torque(const VecRef& q, const VecRef& qd, const VecRef& xa_dd,
                       Eigen::Ref<Eigen::VectorXd> tau_a) override {
    if (!partition_.has_cartesian())
      throw std::logic_error("cartesian_torque: this robot has no Cartesian law (n > 3)");
    return model::cartesian_torque(params_, partition_, laws_, q, qd, xa_dd, tau_a);
  }
  void inverse_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                                    Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                    Eigen::Ref<Eigen::MatrixXd> dtau_dqd) override {
    model::inverse_dynamics_derivatives(params_, laws_.model, q, qd, qdd, dtau_dq, dtau_dqd);
  }
  void forward_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& tau,
                                    Eigen::Ref<Eigen::MatrixXd> dqdd_dq,
                                    Eigen::Ref<Eigen::MatrixXd> dqdd_dqd,
                                    Eigen::Ref<Eigen::MatrixXd> Minv) override {
    model::forward_dynamics_derivatives(params_, laws_.model, q, qd, tau, dqdd_dq, dqdd_dqd, Minv);
  }
  void regressor(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                 Eigen::Ref<Eigen::MatrixXd> Y) override {
    model::regressor(params_, regressor_, q, qd, qdd, Y);
  }

 private:
  TorqueLawData laws_;
  RegressorData regressor_;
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
    throw std::invalid_argument(
        fmt::format("parameters for {} joints given to a {}-joint spec", params.dof(), spec.dof()));
  check_axes(spec, params);
  return std::make_unique<NumericArmModel>(Partition::from_spec(spec), params);
}

}  // namespace underact::model
