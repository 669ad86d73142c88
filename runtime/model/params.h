// Dynamic parameters of a planar serial arm: a runtime value, separate from any workspace.
// The plant holds the true ones; a controller holds an estimate (e.g. delta times the truth).
#pragma once

#include <Eigen/Core>

#include "description/robot_spec.h"

namespace underact {

struct Params {
  Eigen::VectorXd mass;     ///< m_i, kg (dim n)
  Eigen::VectorXd inertia;  ///< I_i about the COM, kg·m² (dim n)
  Eigen::VectorXd length;   ///< l_i, m (dim n)
  Eigen::VectorXd com;      ///< l_ci, m (dim n)
  Eigen::Vector2d gravity{0.0, -9.81};  ///< m/s², base frame

  int dof() const { return static_cast<int>(mass.size()); }

  /// The spec's values.
  static Params from_spec(const description::RobotSpec& spec);
  /// Masses and inertias scaled by delta, as in the paper's uncertainty model (§5).
  Params scaled(double delta) const;
};

}  // namespace underact
