#include "runtime/model/generated_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "description/structure_hash.h"
#include "runtime/model/kernel_cache.h"

namespace underact {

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
  for (int i = 0; spec.has_cartesian() && i < t.actuated; ++i)
    if (spec.cartesian[i] != t.cartesian[i]) return "x_a differs";
  // The rest of the structure: the axis signs and which kinds of offset are parameters.
  if (!t.structure_hash || description::structure_hash(spec) != t.structure_hash)
    return "the geometry differs (axis signs, or which of zero offsets, across offsets of the "
           "next joint and of the COM the arm has)";
  if (t.params_size != params_layout(spec).size * sizeof(double))
    return "the parameter struct differs in size";
  return {};
}

ParamsLayout params_layout(const description::RobotSpec& spec) {
  // docs/abi.md, "Parameters": mass, inertia, length, com (n each), gravity (2), then the kinds
  // of offset the spec has, n each, in this order.
  const std::size_t n = static_cast<std::size_t>(spec.dof());
  ParamsLayout l;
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
        J_(static_cast<std::size_t>(3 * t.dof)) {
    params_changed();
  }

  const char* backend() const override { return "generated"; }
  const KernelTable* kernels() const override { return &t_; }
  const void* kernel_params() const override { return storage_.data(); }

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
  void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) override {
    t_.jacobian(storage_.data(), q.data(), J_.data());
    J = Eigen::Map<const RowMajor>(J_.data(), 3, dof());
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

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  void params_changed() override {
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
std::shared_ptr<const LoadedKernels> runtime_kernels(const description::RobotSpec& spec) {
  const KernelOptions& o = kernel_options();
  if (!o.kernels_file.empty()) return load_kernels(o.kernels_file, spec);
  if (o.generate) return cached_kernels(spec);
  return nullptr;
}

}  // namespace

std::unique_ptr<ArmModel> make_model(const description::RobotSpec& spec, const Params& params,
                                     Backend backend) {
  if (backend == Backend::numeric) return make_numeric_model(spec, params);
  const KernelTable* t = find_compiled_robot(spec.name);
  if (t && !t->baked && kernel_mismatch(*t, spec).empty() && kernel_options().kernels_file.empty())
    return make_generated_model(*t, spec, params);
  if (backend == Backend::generated) {
    // Asked for: every failure is an error.
    if (const auto k = runtime_kernels(spec)) return make_generated_model(k->table(), spec, params, k);
    if (t) return make_generated_model(*t, spec, params);  // says why it does not fit
    throw std::invalid_argument(fmt::format(
        "no generated kernels are compiled in for robot '{}', and run-time generation is off "
        "(the underact command turns it on; or load an object of underact-gen --shared)",
        spec.name));
  }
  try {
    if (const auto k = runtime_kernels(spec)) return make_generated_model(k->table(), spec, params, k);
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

}  // namespace underact
