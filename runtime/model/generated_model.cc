#include "runtime/model/generated_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>

#include "description/rigid_body.h"
#include "description/structure_hash.h"
#include "runtime/model/kernel_cache.h"

namespace underact::model {

std::string kernel_mismatch(const KernelTable& t, const description::RobotSpec& spec) {
  if (spec.name != t.name) return fmt::format("the kernels are for '{}'", t.name);
  if (spec.dof() != t.dof)
    return fmt::format("the kernels have n = {}, the spec n = {}", t.dof, spec.dof());
  const auto act = spec.actuated_joints();
  if (static_cast<int>(act.size()) != t.actuated)
    return fmt::format("the kernels have r = {}, the spec r = {}", t.actuated, act.size());
  for (int i = 0; i < t.actuated; ++i) {
    if (act[i] != t.actuated_joints[i]) return "the actuated joints differ";
    if (spec.controlled[i] != t.controlled[i]) return "q_c differs";
  }
  if (spec.has_cartesian() != t.has_cartesian) return "the Cartesian law differs";
  if (spec.spatial != (t.spatial != 0))
    return spec.spatial ? "the kernels are for a planar arm" : "the kernels are for a spatial arm";
  for (int i = 0; spec.has_cartesian() && i < t.actuated; ++i)
    if (spec.cartesian[i] != t.cartesian[i]) return "x_a differs";
  // The rest of the structure: the axis signs and which kinds of offset are parameters; a
  // spatial arm's joint origins, axes and tip frame.
  if (!t.structure_hash || description::structure_hash(spec) != t.structure_hash)
    return spec.spatial ? "the geometry differs (joint kinds, origins or axes, or the tip frame)"
                        : "the geometry differs (axis signs, or which of zero offsets, across "
                          "offsets of the next joint and of the COM the arm has)";
  if (t.params_size != params_layout(spec).size * sizeof(double))
    return "the parameter struct differs in size";
  return {};
}

ParamsLayout params_layout(const description::RobotSpec& spec) {
  // docs/abi.md, "Parameters": mass, inertia, length, com (n each), gravity (2), then the kinds
  // of offset the spec has, n each, in this order.
  const std::size_t n = static_cast<std::size_t>(spec.dof());
  ParamsLayout l;
  if (spec.spatial) {  // "Spatial arms": mass, first moment, origin inertia, gravity: 10n + 3
    l.size = 10 * n + 3;
    return l;
  }
  l.size = 4 * n + 2;
  std::ptrdiff_t* offsets[] = {&l.zero_offset, &l.length_across, &l.com_across};
  for (std::size_t k = 0; k < description::kOffsetKinds.size(); ++k)
    if ((spec.*description::kOffsetKinds[k].present)()) {
      *offsets[k] = static_cast<std::ptrdiff_t>(l.size);
      l.size += n;
    }
  return l;
}

namespace {

// underact_kernel_table's function pointers are the registry's (kernel_registry.h), in its
// order: after set_params every kernel, then the batched forms, with no other member between
// or after them, each of the signature its entry gives.
template <class T>
struct Signature;
template <class R, class... A>
struct Signature<R (*)(const void*, A...)> {
  static constexpr bool status = std::is_same_v<R, int>;
  static constexpr int inputs = (0 + ... + std::is_same_v<A, const double*>);
  static constexpr int outputs = (0 + ... + std::is_same_v<A, double*>);
  static constexpr int others = static_cast<int>(sizeof...(A)) - inputs - outputs;
};
constexpr std::size_t kPointer = sizeof(void (*)());
constexpr std::size_t kFirstKernel = offsetof(KernelTable, set_params) + kPointer;
constexpr std::size_t kFirstBatch = kFirstKernel + kKernelCount * kPointer;
constexpr int batch_index(KernelId k) {
  int i = 0;
  for (int j = 0; j < static_cast<int>(k); ++j) i += kKernels[j].batch ? 1 : 0;
  return i;
}
#define UNDERACT_CHECK_KERNEL(NAME, IN, OUT, STATUS, BATCH, ...)                           \
  static_assert(offsetof(KernelTable, NAME) ==                                             \
                    kFirstKernel + static_cast<std::size_t>(KernelId::NAME) * kPointer,    \
                "the table's pointer " #NAME " is not where the registry puts it");        \
  static_assert(Signature<decltype(KernelTable::NAME)>::inputs == array_count(IN) &&       \
                    Signature<decltype(KernelTable::NAME)>::outputs == array_count(OUT) && \
                    Signature<decltype(KernelTable::NAME)>::others == 0 &&                 \
                    Signature<decltype(KernelTable::NAME)>::status == (STATUS != 0),       \
                "the table's " #NAME " has another signature than the registry's");        \
  UNDERACT_CHECK_BATCH_##BATCH(NAME, IN, OUT, STATUS)
#define UNDERACT_CHECK_BATCH_0(NAME, IN, OUT, STATUS)
#define UNDERACT_CHECK_BATCH_1(NAME, IN, OUT, STATUS)                                              \
  static_assert(                                                                                   \
      offsetof(KernelTable, NAME##_batch) == kFirstBatch + batch_index(KernelId::NAME) * kPointer, \
      "the table's pointer " #NAME "_batch is not where the registry puts it");                    \
  static_assert(Signature<decltype(KernelTable::NAME##_batch)>::inputs == array_count(IN) &&       \
                    Signature<decltype(KernelTable::NAME##_batch)>::outputs == array_count(OUT) && \
                    Signature<decltype(KernelTable::NAME##_batch)>::others == 1 + (STATUS != 0),   \
                "the table's " #NAME "_batch has another signature than the registry's");
UNDERACT_KERNELS(UNDERACT_CHECK_KERNEL)
static_assert(sizeof(KernelTable) == kFirstBatch + batch_index(KernelId{kKernelCount}) * kPointer,
              "underact_kernel_table has a member after the registry's batched kernels");
#undef UNDERACT_CHECK_KERNEL
#undef UNDERACT_CHECK_BATCH_0
#undef UNDERACT_CHECK_BATCH_1

// Kernel f of the table on the C ABI's arrays: its const double* arguments from `in`, its
// double* ones from `out`, its int* one (a batched law's) `status`, in order.
// Why a table has no pointer for kernel k (its entry's availability).
std::string missing_kernel(KernelId k, const char* robot) {
  const KernelInfo& e = kernel_info(k);
  switch (e.available) {
    case Availability::spatial:
      return fmt::format("{}: robot '{}' does not have it (a planar arm: {} is a spatial arm's)",
                         e.name, robot, e.name);
    case Availability::derivatives:
      return fmt::format(
          "{}: the kernels of robot '{}' were generated without their derivatives (generate "
          "them with underact-gen --derivatives, or DERIVATIVES in underact_add_robot; the "
          "numeric backend has them)",
          e.name, robot);
    case Availability::regressor:
      return fmt::format(
          "{}: the kernels of robot '{}' were generated without their regressor (generate "
          "them with underact-gen --regressor, or REGRESSOR in underact_add_robot; the numeric "
          "backend has it)",
          e.name, robot);
    default:
      return fmt::format(
          "{}: robot '{}' does not have it (it has no Cartesian law: that needs "
          "n <= 3)",
          e.name, robot);
  }
}

template <class R, class... A>
int call_kernel(R (*f)(const void*, A...), KernelId k, const char* robot, const void* p, int count,
                const double* const* in, double* const* out, int* status) {
  if (!f) throw std::logic_error(missing_kernel(k, robot));
  constexpr std::size_t inputs = (std::size_t{0} + ... + std::is_same_v<A, const double*>);
  constexpr std::size_t counts = (std::size_t{0} + ... + std::is_same_v<A, int>);
  auto arg = [&](auto index) {
    constexpr std::size_t i = decltype(index)::value;
    using T = std::tuple_element_t<i, std::tuple<A...>>;
    if constexpr (std::is_same_v<T, int>)
      return count;
    else if constexpr (std::is_same_v<T, const double*>)
      return in[i - counts];
    else if constexpr (std::is_same_v<T, double*>)
      return out[i - counts - inputs];
    else
      return status;
  };
  auto call = [&]<std::size_t... I>(std::index_sequence<I...>) {
    if constexpr (std::is_void_v<R>) {
      f(p, arg(std::integral_constant<std::size_t, I>{})...);
      return 0;
    } else {
      return f(p, arg(std::integral_constant<std::size_t, I>{})...);
    }
  };
  return call(std::index_sequence_for<A...>{});
}

class GeneratedArmModel final : public ArmModel {
 public:
  GeneratedArmModel(const KernelTable& t, Partition part, const Params& params, ParamsLayout layout,
                    std::shared_ptr<const void> owner)
      : ArmModel(std::move(part), params),
        owner_(std::move(owner)),
        t_(t),
        layout_(layout),
        storage_((t.params_size + sizeof(double) - 1) / sizeof(double)),
        M_(static_cast<std::size_t>(t.dof * t.dof)),
        J_(static_cast<std::size_t>(std::max(6 * t.dof, 9))),
        D_(static_cast<std::size_t>(3 * t.dof * t.dof)),
        Y_(static_cast<std::size_t>(t.dof * t.dof * regressor_columns_per_joint(t.spatial != 0))),
        first_moment_(t.spatial ? static_cast<std::size_t>(3 * t.dof) : 0),
        origin_inertia_(t.spatial ? static_cast<std::size_t>(6 * t.dof) : 0) {
    params_changed();
  }

  const char* backend() const override { return "generated"; }
  bool has_derivatives() const override {
    return t_.inverse_dynamics_derivatives && t_.forward_dynamics_derivatives;
  }
  bool has_regressor() const override { return t_.regressor != nullptr; }

  int evaluate(KernelId k, const double* const* in, double* const* out) override {
    switch (k) {
#define UNDERACT_EVALUATE(NAME, ...) \
  case KernelId::NAME:               \
    return call_kernel(t_.NAME, k, t_.name, storage_.data(), 0, in, out, nullptr);
      UNDERACT_KERNELS(UNDERACT_EVALUATE)
#undef UNDERACT_EVALUATE
    }
    return ArmModel::evaluate(k, in, out);
  }
  int evaluate_batch(KernelId k, int count, const double* const* in, double* const* out,
                     int* status) override {
    switch (k) {  // the batched kernel where the registry gives one, else state by state
#define UNDERACT_EVALUATE_BATCH(NAME, IN, OUT, STATUS, BATCH, ...) UNDERACT_BATCH_CASE_##BATCH(NAME)
#define UNDERACT_BATCH_CASE_0(NAME)
#define UNDERACT_BATCH_CASE_1(NAME) \
  case KernelId::NAME:              \
    return call_kernel(t_.NAME##_batch, k, t_.name, storage_.data(), count, in, out, status);
      UNDERACT_KERNELS(UNDERACT_EVALUATE_BATCH)
      default:
        return ArmModel::evaluate_batch(k, count, in, out, status);
    }
  }
  bool batched(KernelId k) const override {
    switch (k) {
#undef UNDERACT_BATCH_CASE_1
#define UNDERACT_BATCH_CASE_1(NAME) \
  case KernelId::NAME:              \
    return t_.NAME##_batch != nullptr;
      UNDERACT_KERNELS(UNDERACT_EVALUATE_BATCH)
#undef UNDERACT_EVALUATE_BATCH
#undef UNDERACT_BATCH_CASE_0
#undef UNDERACT_BATCH_CASE_1
      default:
        return false;
    }
  }

  void mass_matrix(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) override {
    t_.mass_matrix(storage_.data(), q.data(), M_.data());
    M = Eigen::Map<const RowMajor>(M_.data(), dof(), dof());
  }
  void bias(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> b) override {
    t_.bias(storage_.data(), q.data(), qd.data(), b.data());
  }
  void dynamics(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::MatrixXd> M,
                Eigen::Ref<Eigen::VectorXd> b) override {
    t_.dynamics(storage_.data(), q.data(), qd.data(), M_.data(), b.data());
    M = Eigen::Map<const RowMajor>(M_.data(), dof(), dof());
  }
  void forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                        Eigen::Ref<Eigen::VectorXd> qdd) override {
    t_.forward_dynamics(storage_.data(), q.data(), qd.data(), tau.data(), qdd.data());
  }
  void braked_forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                               Eigen::Ref<Eigen::VectorXd> qa_dd,
                               Eigen::Ref<Eigen::VectorXd> hold) override {
    t_.braked_forward_dynamics(storage_.data(), q.data(), qd.data(), tau.data(), qa_dd.data(),
                               hold.data());
  }
  void tip(const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) override {
    t_.tip(storage_.data(), q.data(), x.data());
  }
  void tip_rotation(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> R) override {
    if (!t_.tip_rotation) throw std::logic_error("tip_rotation: a planar arm does not have it");
    t_.tip_rotation(storage_.data(), q.data(), J_.data());
    R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(J_.data());
  }
  void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) override {
    t_.jacobian(storage_.data(), q.data(), J_.data());
    J = Eigen::Map<const RowMajor>(J_.data(), task_rows(), dof());
  }
  void jacobian_dot_qd(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> a) override {
    t_.jacobian_dot_qd(storage_.data(), q.data(), qd.data(), a.data());
  }
  int joint_torque(const VecRef& q, const VecRef& qd, const VecRef& qc_dd,
                   Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return t_.joint_torque(storage_.data(), q.data(), qd.data(), qc_dd.data(), tau_a.data());
  }
  int braked_torque(const VecRef& q, const VecRef& qd, const VecRef& qa_dd,
                    Eigen::Ref<Eigen::VectorXd> tau_a) override {
    return t_.braked_torque(storage_.data(), q.data(), qd.data(), qa_dd.data(), tau_a.data());
  }
  int cartesian_torque(const VecRef& q, const VecRef& qd, const VecRef& xa_dd,
                       Eigen::Ref<Eigen::VectorXd> tau_a) override {
    if (!t_.cartesian_torque)
      throw std::logic_error("cartesian_torque: this robot has no Cartesian law (n > 3)");
    return t_.cartesian_torque(storage_.data(), q.data(), qd.data(), xa_dd.data(), tau_a.data());
  }
  void inverse_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                                    Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                    Eigen::Ref<Eigen::MatrixXd> dtau_dqd) override {
    double* out[] = {D_.data(), D_.data() + dof() * dof()};
    const double* in[] = {q.data(), qd.data(), qdd.data()};
    evaluate(KernelId::inverse_dynamics_derivatives, in, out);
    dtau_dq = Eigen::Map<const RowMajor>(out[0], dof(), dof());
    dtau_dqd = Eigen::Map<const RowMajor>(out[1], dof(), dof());
  }
  void forward_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& tau,
                                    Eigen::Ref<Eigen::MatrixXd> dqdd_dq,
                                    Eigen::Ref<Eigen::MatrixXd> dqdd_dqd,
                                    Eigen::Ref<Eigen::MatrixXd> Minv) override {
    double* out[] = {D_.data(), D_.data() + dof() * dof(), D_.data() + 2 * dof() * dof()};
    const double* in[] = {q.data(), qd.data(), tau.data()};
    evaluate(KernelId::forward_dynamics_derivatives, in, out);
    dqdd_dq = Eigen::Map<const RowMajor>(out[0], dof(), dof());
    dqdd_dqd = Eigen::Map<const RowMajor>(out[1], dof(), dof());
    Minv = Eigen::Map<const RowMajor>(out[2], dof(), dof());
  }
  void regressor(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                 Eigen::Ref<Eigen::MatrixXd> Y) override {
    double* out[] = {Y_.data()};
    const double* in[] = {q.data(), qd.data(), qdd.data()};
    evaluate(KernelId::regressor, in, out);
    Y = Eigen::Map<const RowMajor>(out[0], dof(), regressor_columns());
  }

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  void params_changed() override {
    if (params_.spatial()) {
      // The kernels take each link in the linear form (m, m c, I_o: docs/abi.md, "Spatial
      // arms"), converted here once per parameter set, not in every kernel at every state.
      for (int i = 0; i < dof(); ++i) {
        const auto c = params_.com3.col(i);
        const auto I = params_.inertia3.col(i);
        const description::LinearInertia l = description::linear_inertia(
            params_.mass[i], {c[0], c[1], c[2]}, {I[0], I[1], I[2], I[3], I[4], I[5]});
        std::copy(l.first_moment.begin(), l.first_moment.end(), first_moment_.begin() + 3 * i);
        std::copy(l.origin_inertia.begin(), l.origin_inertia.end(),
                  origin_inertia_.begin() + 6 * i);
      }
      t_.set_params(storage_.data(), params_.mass.data(), origin_inertia_.data(), nullptr,
                    first_moment_.data(), params_.gravity3.data());
      return;
    }
    t_.set_params(storage_.data(), params_.mass.data(), params_.inertia.data(),
                  params_.length.data(), params_.com.data(), params_.gravity.data());
    // The offsets follow in NAME_params where the spec has them; a kind it does not have is an
    // exact zero in the kernels, so a non-zero value there cannot be honoured.
    const int n = dof();
    for (auto [offset, values, what] :
         {std::tuple{layout_.zero_offset, &params_.zero_offset, "zero offsets"},
          std::tuple{layout_.length_across, &params_.length_across,
                     "across offsets of the next joint"},
          std::tuple{layout_.com_across, &params_.com_across, "across offsets of the COM"}}) {
      if (offset >= 0)
        std::copy(values->data(), values->data() + n, storage_.begin() + offset);
      else if (!values->isZero(0.0))
        throw std::invalid_argument(fmt::format(
            "the generated kernels of '{}' have no {} (the spec has none): the parameters' are "
            "not zero",
            t_.name, what));
    }
  }

  std::shared_ptr<const void> owner_;  // keeps a loaded object's code mapped
  const KernelTable& t_;
  ParamsLayout layout_;
  std::vector<double> storage_;  // the NAME_params struct: doubles only
  std::vector<double> M_, J_;    // row-major results
  std::vector<double> D_;        // the derivative kernels' n x n results, row-major, one by one
  std::vector<double> Y_;        // the regressor's n x P, row-major
  // A spatial arm's links in the linear form, as set_params takes them: 3 and 6 per link.
  std::vector<double> first_moment_, origin_inertia_;
};

}  // namespace

std::unique_ptr<ArmModel> make_generated_model(const KernelTable& table,
                                               const description::RobotSpec& spec,
                                               const Params& params,
                                               std::shared_ptr<const void> owner) {
  if (const std::string why = kernel_mismatch(table, spec); !why.empty())
    throw std::invalid_argument(fmt::format(
        "the generated kernels of '{}' do not fit the spec {}: {}", table.name, spec.file, why));
  if (table.baked)
    throw std::invalid_argument(fmt::format(
        "the kernels of '{}' are baked (--bake) and would ignore the parameters", table.name));
  if (params.dof() != spec.dof())
    throw std::invalid_argument("parameters and spec differ in the number of joints");
  check_axes(spec, params);
  return std::make_unique<GeneratedArmModel>(table, Partition::from_spec(spec), params,
                                             params_layout(spec), std::move(owner));
}

namespace {

/// Kernels for a spec that is not compiled in: the explicit object (--kernels) or the cache's;
/// null where run-time generation is off.
std::shared_ptr<const LoadedKernels> runtime_kernels(const description::RobotSpec& spec,
                                                     bool derivatives) {
  const KernelOptions& o = kernel_options();
  if (!o.kernels_file.empty()) return load_kernels(o.kernels_file, spec);
  if (o.generate) return cached_kernels(spec, derivatives);
  return nullptr;
}

}  // namespace

std::unique_ptr<ArmModel> make_model(const description::RobotSpec& spec, const Params& params,
                                     Backend backend, bool derivatives) {
  if (backend == Backend::numeric) return make_numeric_model(spec, params);
  const KernelTable* t = find_compiled_robot(spec.name);
  if (t && !t->baked && kernel_mismatch(*t, spec).empty() && kernel_options().kernels_file.empty())
    return make_generated_model(*t, spec, params);
  if (backend == Backend::generated) {
    // Asked for: every failure is an error.
    if (const auto k = runtime_kernels(spec, derivatives))
      return make_generated_model(k->table(), spec, params, k);
    if (t) return make_generated_model(*t, spec, params);  // says why it does not fit
    throw std::invalid_argument(fmt::format(
        "no generated kernels are compiled in for robot '{}', and run-time generation is off "
        "(the underact command turns it on; or load an object of underact-gen --shared)",
        spec.name));
  }
  try {
    if (const auto k = runtime_kernels(spec, derivatives))
      return make_generated_model(k->table(), spec, params, k);
  } catch (const KernelError& e) {
    if (!kernel_options().kernels_file.empty() || e.bad_input()) throw;
    // Not asked for: the numeric model does the same job, slower. Say so once per robot.
    static std::mutex warned_mutex;
    static std::vector<std::string> warned;
    std::lock_guard<std::mutex> lock(warned_mutex);
    if (std::find(warned.begin(), warned.end(), spec.name) == warned.end()) {
      warned.push_back(spec.name);
      fmt::print(stderr, "underact: warning: using the numeric model for '{}': {}\n", spec.name,
                 e.what());
    }
  }
  return make_numeric_model(spec, params);
}

}  // namespace underact::model
