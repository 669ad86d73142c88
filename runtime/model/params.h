// Dynamic parameters of a planar serial arm: a runtime value, separate from any workspace.
// The plant holds the true ones; a controller holds an estimate (e.g. delta times the truth).
#pragma once

#include <Eigen/Core>

#include "description/robot_spec.h"

namespace underact {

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

  int dof() const { return static_cast<int>(mass.size()); }

  /// n links, every value zero, the axes +1: the paper's geometry, to be filled in.
  static Params sized(int n);
  /// The spec's values.
  static Params from_spec(const description::RobotSpec& spec);
  /// Masses and inertias scaled by delta, as in the paper's uncertainty model (§5).
  Params scaled(double delta) const;
};

}  // namespace underact
