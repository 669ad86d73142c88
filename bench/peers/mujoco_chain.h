// The same planar chain as an MJCF model in MuJoCo, an independent multibody engine.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>

#include "runtime/model/params.h"

namespace underact::peers {

/// MJCF text for a planar chain of hinge joints about z (or -z where the axis is -1), with
/// the zero offsets as the bodies' rotations and the across offsets in the body and COM
/// positions: description::mjcf_model of a spec with these values. The spec's inertia is about
/// the COM, which is what MJCF's <inertial> takes; the x and y moments do not enter planar
/// motion and are set to keep MuJoCo's triangle inequality. Spatial parameters
/// (p.spatial()) give their arm: its geometry with these masses, COMs, inertias and gravity.
std::string mjcf_chain(const model::Params& p);

/// An mjModel loaded from MJCF text (through a temporary file); throws std::runtime_error with
/// MuJoCo's message if it does not load. Free it with mj_deleteModel.
mjModel* load_mjcf(const std::string& xml);
/// The same from an MJCF file.
mjModel* load_mjcf_file(const std::string& path);

/// An mjModel/mjData pair for a chain; loads through a temporary file.
class MujocoChain {
 public:
  explicit MujocoChain(const model::Params& p);
  /// Over a loaded model (load_mjcf_file), which it then owns.
  explicit MujocoChain(mjModel* model);
  ~MujocoChain();
  MujocoChain(const MujocoChain&) = delete;
  MujocoChain& operator=(const MujocoChain&) = delete;

  /// Runs MuJoCo's forward computations at (q, qd): mass matrix and bias forces.
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  Eigen::MatrixXd mass_matrix() const;  ///< mj_fullM of qM
  Eigen::VectorXd bias() const;         ///< qfrc_bias: Coriolis, centrifugal and gravity
  /// Runs mj_forward at (q, qd) with the joint torques tau applied (qfrc_applied): qdd is
  /// MuJoCo's qacc = M^-1 (tau - qfrc_bias). All dim n.
  void forward_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& tau, Eigen::Ref<Eigen::VectorXd> qdd);

  mjModel* model() const { return m_; }
  mjData* data() const { return d_; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

}  // namespace underact::peers
