// Dynamic parameters of a serial arm, planar or spatial: a runtime value, separate from any
// workspace. The plant holds the true ones; a controller holds an estimate (e.g. delta times the
// truth).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "description/robot_spec.h"

namespace underact::model {

/// The kinematic structure of a spatial arm (docs/spec.md, "Spatial arms"): its joints' kinds,
/// origins and axes and the tip frame. Structural like the planar axis signs: the generated
/// kernels have it built in as constants, so it is not an estimate and set_params may not
/// change it.
struct SpatialGeometry {
  std::vector<description::JointType> type;  ///< n
  std::vector<Eigen::Isometry3d> origin;     ///< joint i's frame in link i-1's at q_i = 0 (n)
  Eigen::Matrix3Xd axis;                     ///< unit, in link i's frame (3 x n)
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  ///< the tip frame in link n's frame
  bool operator==(const SpatialGeometry& o) const;
};

struct Params {
  Eigen::VectorXd mass;     ///< m_i, kg (dim n)
  Eigen::VectorXd inertia;  ///< I_i about the COM, kg·m² (dim n)
  Eigen::VectorXd length;   ///< l_i, m (dim n): the next joint (the tip) along link i's x axis
  Eigen::VectorXd com;      ///< l_ci, m (dim n): the COM along link i's x axis
  Eigen::Vector2d gravity{0.0, -9.81};  ///< m/s², base frame
  // The general geometry (docs/spec.md, "Frames"): theta_i = theta_(i-1) + a_i q_i + o_i, the
  // next joint at R(theta_i) (l_i, length_across_i) from joint i, the COM at
  // R(theta_i) (l_ci, com_across_i). The paper's geometry: a = 1, the rest zero.
  Eigen::VectorXd axis;           ///< a_i, +1 or -1 (dim n): structural, not an estimate
  Eigen::VectorXd zero_offset;    ///< o_i, rad (dim n)
  Eigen::VectorXd length_across;  ///< m (dim n)
  Eigen::VectorXd com_across;     ///< m (dim n)

  // Spatial arms (docs/spec.md, "Spatial arms"); a planar arm has no geometry and these empty.
  // The masses are `mass`; the planar fields above are zero.
  std::shared_ptr<const SpatialGeometry> geometry;  ///< null for a planar arm
  Eigen::Matrix3Xd com3;                            ///< link i's COM in its frame, m (3 x n)
  /// kg·m², about link i's COM in its frame's axes: ixx, ixy, ixz, iyy, iyz, izz (6 x n).
  Eigen::Matrix<double, 6, Eigen::Dynamic> inertia3;
  Eigen::Vector3d gravity3{0.0, 0.0, -9.81};  ///< m/s², base frame

  int dof() const { return static_cast<int>(mass.size()); }
  bool spatial() const { return geometry != nullptr; }

  /// n links, every value zero, the axes +1: the paper's geometry, to be filled in.
  static Params sized(int n);
  /// The spec's values.
  static Params from_spec(const description::RobotSpec& spec);
  /// Masses and inertias (planar and spatial) scaled by delta, as in the paper's uncertainty
  /// model (§5).
  Params scaled(double delta) const;
};

}  // namespace underact::model
