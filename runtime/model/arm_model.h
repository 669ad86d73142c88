// The model concept of the runtime: one arm's dynamics, kinematics and torque laws with one set
// of parameters, behind one interface whether it is computed by the numeric reference model or
// by the generated kernels of a compiled-in robot. The plant holds one with the true parameters,
// a controller one with its estimate. No method allocates.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/model/kernel_registry.h"
#include "runtime/model/params.h"
#include "runtime/model/partition.h"

namespace underact::model {

using VecRef = Eigen::Ref<const Eigen::VectorXd>;

class ArmModel {
 public:
  virtual ~ArmModel() = default;

  int dof() const { return partition_.n; }
  const Partition& partition() const { return partition_; }
  const Params& params() const { return params_; }
  /// Replaces the parameters (same n); copies into storage sized at construction, so it
  /// allocates nothing. Throws std::invalid_argument for another n or other axis signs (they
  /// are the arm's structure, built into generated kernels), and from the generated backend for
  /// an offset of a kind its spec does not have (its kernels take that kind as zero).
  void set_params(const Params& p) {
    if (p.dof() != dof()) throw std::invalid_argument("set_params: wrong number of joints");
    if (p.axis != params_.axis)
      throw std::invalid_argument("set_params: the axis signs are structural and may not change");
    if (p.spatial() != params_.spatial() ||
        (p.spatial() && p.geometry != params_.geometry && !(*p.geometry == *params_.geometry)))
      throw std::invalid_argument(
          "set_params: a spatial arm's geometry is structural and may not change");
    params_.mass = p.mass;  // same sizes: Eigen copies without allocating
    params_.inertia = p.inertia;
    params_.length = p.length;
    params_.com = p.com;
    params_.gravity = p.gravity;
    params_.zero_offset = p.zero_offset;
    params_.length_across = p.length_across;
    params_.com_across = p.com_across;
    params_.com3 = p.com3;
    params_.inertia3 = p.inertia3;
    params_.gravity3 = p.gravity3;
    params_changed();
  }
  /// "numeric" or "generated".
  virtual const char* backend() const = 0;

  /// Kernel k of the registry (kernel_registry.h) at one state, on the C ABI's arrays
  /// (docs/abi.md): in[i] its i-th input and out[i] its i-th output in the registry's order,
  /// matrices row-major. Returns its status (0 for a kernel without one). The generated backend
  /// calls its kernel on these arrays; the numeric one maps them onto the methods below. Throws
  /// std::logic_error for a kernel the arm does not have (cartesian_torque with n > 3,
  /// tip_rotation on a planar arm).
  virtual int evaluate(KernelId k, const double* const* in, double* const* out);
  /// Kernel k over `count` states, as the table's *_batch kernels take them: every array in
  /// structure of arrays (element i of state j at [i * count + j]). `status` (count ints; may be
  /// null for a kernel without a status) gets each state's; returns how many are 1. Any kernel
  /// of the registry: the generated backend runs its batched kernel where it has one
  /// (batched(k)), else, and the numeric backend always, it evaluates state by state. Allocates
  /// nothing.
  virtual int evaluate_batch(KernelId k, int count, const double* const* in, double* const* out,
                             int* status);
  /// Whether evaluate_batch(k) runs one batched kernel over all the states.
  virtual bool batched(KernelId) const { return false; }
  /// Whether this arm has the derivative kernels (inverse_dynamics_derivatives,
  /// forward_dynamics_derivatives): the numeric backend always; the generated one where its
  /// kernels were generated with them (underact-gen --derivatives), else they throw
  /// std::logic_error saying so.
  virtual bool has_derivatives() const { return true; }
  /// Whether this arm has the regressor kernel: the numeric backend always; the generated one
  /// where its kernels were generated with it (underact-gen --regressor), else it throws
  /// std::logic_error saying so.
  virtual bool has_regressor() const { return true; }
  /// Whether this arm has kernel k (kernel_available for its shape, has_derivatives() and
  /// has_regressor()).
  bool has_kernel(KernelId k) const {
    return kernel_available(kernel_info(k), partition_.spatial, partition_.has_cartesian(),
                            has_derivatives(), has_regressor());
  }
  /// The regressor's columns: n * regressor_columns_per_joint (kernel_registry.h).
  int regressor_columns() const { return dof() * regressor_columns_per_joint(partition_.spatial); }
  /// The shape per state of kernel k's input i (i < its inputs), then of its outputs.
  ArrayShape array_shape(KernelId k, int i) const {
    return shapes_[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  }

  virtual void mass_matrix(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) = 0;  ///< eq. (1)
  virtual void bias(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::VectorXd> b) = 0;
  /// M and b together (the generated backend shares their work in one kernel).
  virtual void dynamics(const VecRef& q, const VecRef& qd, Eigen::Ref<Eigen::MatrixXd> M,
                        Eigen::Ref<Eigen::VectorXd> b) {
    mass_matrix(q, M);
    bias(q, qd, b);
  }
  /// qdd = M^-1 (tau - b): the forward dynamics with every joint free. tau: dim n.
  virtual void forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                                Eigen::Ref<Eigen::VectorXd> qdd) = 0;
  /// The arm with every passive joint braked (the passive velocities in qd taken as zero):
  /// qa_dd = M_aa^-1 (tau_a - b_a), eq. (21) solved, and the brakes' holding torques
  /// hold = M_pa qa_dd + b_p - tau_p (eq. (2), second line, with qp_dd = 0). tau: the generalised
  /// force on all n joints; qa_dd: dim r, hold: dim p, spec order.
  virtual void braked_forward_dynamics(const VecRef& q, const VecRef& qd, const VecRef& tau,
                                       Eigen::Ref<Eigen::VectorXd> qa_dd,
                                       Eigen::Ref<Eigen::VectorXd> hold) = 0;
  /// The tip: planar (x, y, phi); spatial its position (x, y, z) in the base frame.
  virtual void tip(const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) = 0;
  /// The tip frame's rotation in the base frame (3 x 3); spatial arms only (std::logic_error on
  /// a planar one).
  virtual void tip_rotation(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> R) = 0;
  /// J of eq. (7), m x n (task_rows: planar 3, rows (x, y, phi); spatial 6, the tip's linear
  /// then angular velocity in the base frame).
  virtual void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) = 0;
  /// Jdot qd of eq. (8), m rows as J's.
  virtual void jacobian_dot_qd(const VecRef& q, const VecRef& qd,
                               Eigen::Ref<Eigen::VectorXd> a) = 0;
  /// The rows of J: 3 (planar) or 6 (spatial).
  int task_rows() const { return model::task_rows(partition_.spatial); }
  /// eq. (20); qc_dd in the order of partition().controlled. Returns 0, or 1 if M_pd is singular.
  virtual int joint_torque(const VecRef& q, const VecRef& qd, const VecRef& qc_dd,
                           Eigen::Ref<Eigen::VectorXd> tau_a) = 0;
  /// eq. (21), passive joints locked; qa_dd in the order of partition().actuated.
  virtual int braked_torque(const VecRef& q, const VecRef& qd, const VecRef& qa_dd,
                            Eigen::Ref<Eigen::VectorXd> tau_a) = 0;
  /// eq. (12); xa_dd in the order of partition().cartesian. Returns 1 if J or M_p K_p is singular.
  virtual int cartesian_torque(const VecRef& q, const VecRef& qd, const VecRef& xa_dd,
                               Eigen::Ref<Eigen::VectorXd> tau_a) = 0;
  /// d tau / dq and d tau / dqd of tau = M(q) qdd + b(q, qd), eq. (1), at fixed qdd: n x n
  /// each, entry (i, j) = d tau_i / d x_j (d tau / d qdd is M). The numeric backend by central
  /// differences of its inverse dynamics (numeric_model.h, central_differences).
  virtual void inverse_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                                            Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                            Eigen::Ref<Eigen::MatrixXd> dtau_dqd) = 0;
  /// The derivatives of qdd = M^-1 (tau - b), eq. (1) solved, at fixed tau: d qdd / dq,
  /// d qdd / dqd (n x n, entry (i, j) = d qdd_i / d x_j) and M^-1 = d qdd / d tau.
  virtual void forward_dynamics_derivatives(const VecRef& q, const VecRef& qd, const VecRef& tau,
                                            Eigen::Ref<Eigen::MatrixXd> dqdd_dq,
                                            Eigen::Ref<Eigen::MatrixXd> dqdd_dqd,
                                            Eigen::Ref<Eigen::MatrixXd> Minv) = 0;
  /// Y(q, qd, qdd), n x regressor_columns(), with tau = Y pi: M(q) qdd + b(q, qd) of eq. (1)
  /// plus each joint's viscous and Coulomb friction (viscous_i qd_i + coulomb_i sign(qd_i)),
  /// linear in the parameter vector pi (regressor.h: its layout, and pi of a Params). The
  /// numeric backend from its inverse dynamics at parameter sets that single out each column.
  virtual void regressor(const VecRef& q, const VecRef& qd, const VecRef& qdd,
                         Eigen::Ref<Eigen::MatrixXd> Y) = 0;

 protected:
  /// Called after set_params() replaced params_ (a backend that keeps its own copy updates it).
  virtual void params_changed() {}
  ArmModel(Partition part, Params params);
  Partition partition_;
  Params params_;

 private:
  // evaluate's map of kernel k's arrays onto the typed method f.
  template <class R, class... A>
  int call_method(R (ArmModel::*f)(A...), KernelId k, const double* const* in, double* const* out);

  static constexpr int kMaxArrays = kMaxKernelInputs + kMaxKernelOutputs;
  std::array<std::array<ArrayShape, kMaxArrays>, kKernelCount> shapes_;
  std::vector<double> state_;     // evaluate_batch's one state: its inputs, then its outputs
  std::vector<double> matrices_;  // evaluate's column-major matrices, one region per output
  std::size_t matrix_size_ = 0;   // the doubles of each region
};

/// Throws std::invalid_argument unless the parameters' axis signs are the spec's.
void check_axes(const description::RobotSpec& spec, const Params& params);

/// The numeric reference backend (any spec).
std::unique_ptr<ArmModel> make_numeric_model(const description::RobotSpec& spec,
                                             const Params& params);

enum class Backend { best, numeric, generated };

/// The generated backend where the spec's robot is compiled in (by name, and with the same
/// joints and partition), else kernels generated at run time where that is on
/// (kernel_cache.h; with their derivative kernels where `derivatives` asks), else the numeric
/// one; `generated` throws if none is available. Compiled-in kernels are taken as they are,
/// with or without their derivatives (has_derivatives()).
std::unique_ptr<ArmModel> make_model(const description::RobotSpec& spec, const Params& params,
                                     Backend backend = Backend::best, bool derivatives = false);

}  // namespace underact::model
