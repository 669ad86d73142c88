// The regressor of the arm's dynamics with friction: tau = Y(q, qd, qdd) pi, eq. (1) plus
// viscous and Coulomb friction, linear in the parameter vector pi (docs/identification.md).
//
// pi has regressor_columns_per_joint (kernel_registry.h) entries per joint i, in this order:
//   planar:  m_i, mx_i, my_i, zz_i, fv_i, fc_i
//   spatial: m_i, mx_i, my_i, mz_i, xx_i, xy_i, xz_i, yy_i, yz_i, zz_i, fv_i, fc_i
// m the mass, (mx, my, mz) = m c the first moments of link i in its own frame (planar: along
// and across the link; spatial: the frame of joint i, URDF's), (xx .. zz) the inertia tensor's
// entries about that frame's origin (not the COM), I_o = I_c + m (c^T c 1 - c c^T) (planar:
// zz = I + m (l_c^2 + l_across^2)), fv the viscous coefficient and fc the Coulomb level of
// joint i's friction, f_i = fv_i qd_i + fc_i sign(qd_i) (the plant's friction,
// runtime/sim/friction.h, without its smoothing and its breakaway peak), sign(0) = 0.
#pragma once

#include <Eigen/Core>

#include "runtime/coupling/base_parameters.h"
#include "runtime/model/numeric_model.h"
#include "runtime/model/params.h"

namespace underact::model {

/// The names of pi's entries, "m1", "mx1", ... "fc1", "m2", ... (base_parameters.h).
using coupling::regressor_parameter_names;

/// pi of the parameters p (their COM-frame inertias moved to the link frame's origin) and of
/// the joints' friction (viscous, coulomb: dim n each, N·m·s/rad and N·m).
Eigen::VectorXd parameter_vector(const Params& p, const Eigen::VectorXd& viscous,
                                 const Eigen::VectorXd& coulomb);

/// Scratch for the numeric regressor of an n-joint arm, sized once.
struct RegressorData {
  RegressorData(const Params& p);
  Params unit;            ///< p's geometry with the inertial parameters singling out one column
  NumericData model;      ///< the inverse dynamics' scratch
  Eigen::VectorXd tau;    ///< one column (dim n)
  Eigen::VectorXd m_col;  ///< the mass column of the body at hand (dim n)
  Eigen::Matrix<double, Eigen::Dynamic, 6> inertia_cols;  ///< its inertia columns (n x 6)
};

/// Y(q, qd, qdd) of the numeric reference model (n x n * regressor_columns_per_joint), from its
/// inverse dynamics (numeric_model.h) at parameter sets that each single out a column: body k
/// alone with m = 1 at the origin gives the mass column; with m = 0 and a unit inertia entry,
/// that inertia's column; with m = 1 at a unit offset along an axis, the mass and that first
/// moment's column and the inertia m (c^T c 1 - c c^T) it adds about the origin, which are
/// subtracted. Friction's columns are qd_i and sign(qd_i) in row i. Planar or spatial (the
/// parameters say which). Allocates nothing.
void regressor(const Params& p, RegressorData& d, const VecRef& q, const VecRef& qd,
               const VecRef& qdd, Eigen::Ref<Eigen::MatrixXd> Y);

}  // namespace underact::model
