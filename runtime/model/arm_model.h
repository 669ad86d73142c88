// The model concept of the runtime: one arm's dynamics, kinematics and torque laws with one set
// of parameters, behind one interface whether it is computed by the numeric reference model or
// by the generated kernels of a compiled-in robot. The plant holds one with the true parameters,
// a controller one with its estimate. No method allocates.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>

#include "runtime/model/kernel_table.h"
#include "runtime/model/params.h"
#include "runtime/model/partition.h"

namespace underact {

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
    params_.mass = p.mass;  // same sizes: Eigen copies without allocating
    params_.inertia = p.inertia;
    params_.length = p.length;
    params_.com = p.com;
    params_.gravity = p.gravity;
    params_.zero_offset = p.zero_offset;
    params_.length_across = p.length_across;
    params_.com_across = p.com_across;
    params_changed();
  }
  /// "numeric" or "generated".
  virtual const char* backend() const = 0;
  /// The generated kernels behind this model and the parameter block they take (NAME_params,
  /// kept current by set_params), for a caller that runs them over many states itself (the
  /// Python package); null for the numeric backend. Valid while the model lives.
  virtual const KernelTable* kernels() const { return nullptr; }
  virtual const void* kernel_params() const { return nullptr; }

  virtual void mass_matrix(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) = 0;    ///< eq. (1)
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
  virtual void tip(const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) = 0;            ///< (x, y, phi)
  virtual void jacobian(const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) = 0;       ///< 3 x n, eq. (7)
  virtual void jacobian_dot_qd(const VecRef& q, const VecRef& qd,
                               Eigen::Ref<Eigen::VectorXd> a) = 0;                 ///< 3
  /// eq. (20); qc_dd in the order of partition().controlled. Returns 0, or 1 if M_pd is singular.
  virtual int joint_torque(const VecRef& q, const VecRef& qd, const VecRef& qc_dd,
                           Eigen::Ref<Eigen::VectorXd> tau_a) = 0;
  /// eq. (21), passive joints locked; qa_dd in the order of partition().actuated.
  virtual int braked_torque(const VecRef& q, const VecRef& qd, const VecRef& qa_dd,
                            Eigen::Ref<Eigen::VectorXd> tau_a) = 0;
  /// eq. (12); xa_dd in the order of partition().cartesian. Returns 1 if J or M_p K_p is singular.
  virtual int cartesian_torque(const VecRef& q, const VecRef& qd, const VecRef& xa_dd,
                               Eigen::Ref<Eigen::VectorXd> tau_a) = 0;

 protected:
  /// Called after set_params() replaced params_ (a backend that keeps its own copy updates it).
  virtual void params_changed() {}
  ArmModel(Partition part, Params params) : partition_(std::move(part)), params_(std::move(params)) {}
  Partition partition_;
  Params params_;
};

/// Throws std::invalid_argument unless the parameters' axis signs are the spec's.
void check_axes(const description::RobotSpec& spec, const Params& params);

/// The numeric reference backend (any spec).
std::unique_ptr<ArmModel> make_numeric_model(const description::RobotSpec& spec,
                                             const Params& params);

enum class Backend { best, numeric, generated };

/// The generated backend where the spec's robot is compiled in (by name, and with the same
/// joints and partition), else the numeric one; `generated` throws if it is not available.
std::unique_ptr<ArmModel> make_model(const description::RobotSpec& spec, const Params& params,
                                     Backend backend = Backend::best);

}  // namespace underact
