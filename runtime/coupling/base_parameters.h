// The base parameters of a regressor (docs/identification.md, "Base parameters"): which
// combinations of the parameter vector pi the torques tau = Y pi determine. Some columns of Y
// vanish on every state (link 1's mass on a revolute joint) and some are combinations of others
// (link 2's mass on a planar arm acts as a point mass at link 1's tip), so Y pi = Y_b pi_b with
// pi_b = pi_base + beta pi_dependent, Y_b the independent columns.
//
// Found numerically, once per structure: the regressors of random states stacked (their rows
// span Y's row space with probability one), each column scaled to unit norm, the columns taken
// greedily in a priority order (kept where its part orthogonal to those kept before exceeds
// `tolerance`), and beta by least squares of the dependent columns on the kept ones.
//
// A bottom layer (Eigen only): the model layer's identification and underact-gen's --stats
// share it, each with its own regressor.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace underact::coupling {

/// The names of the regressor's parameters (pi's layout: runtime/model/regressor.h): per joint
/// i (from 1) planar m, mx, my, zz, fv, fc; spatial m, mx, my, mz, xx, xy, xz, yy, yz, zz, fv,
/// fc; each name followed by i ("zz2").
std::vector<std::string> regressor_parameter_names(int n, bool spatial);

/// The order base_parameters() keeps columns in: every joint's inertia entries (zz, then
/// xx, xy, xz, yz), first moments mx, my and friction first, then yy and mz, the masses last,
/// joints from 1 to n within each group: so a mass regroups into the first moments and
/// inertias of the links before it, and yy into xx, as in the classic symbolic regrouping
/// (Khalil and Dombre, "Modeling, identification and control of robots", 2002, ch. 12).
std::vector<int> regressor_priority(int n, bool spatial);

struct BaseParameters {
  int columns = 0;             ///< pi's dimension
  std::vector<int> base;       ///< the kept columns, ascending
  std::vector<int> dependent;  ///< the others, ascending (a column that vanishes among them)
  /// base.size() x dependent.size(): Y's dependent columns are its base columns times beta,
  /// so base parameter j is pi[base[j]] + sum_k beta(j, k) pi[dependent[k]].
  Eigen::MatrixXd beta;
  /// pi_b of a full parameter vector pi.
  Eigen::VectorXd of(const Eigen::VectorXd& pi) const;
  /// W's base columns (W: rows of Y, all columns).
  Eigen::MatrixXd base_columns(const Eigen::MatrixXd& W) const;
};

/// The base parameters of the stacked regressor W (rows x columns), keeping columns in the
/// order `priority` (every column once). Entries of beta below 1e-9 of its largest (or of 1)
/// are exact zeros.
BaseParameters base_parameters(const Eigen::MatrixXd& W, const std::vector<int>& priority,
                               double tolerance = 1e-8);

/// One line per base parameter: "  zz1 + 0.09 m2" (its name, then each dependent parameter it
/// regroups, with beta's coefficient), then the parameters that vanish from tau.
std::string format_base_parameters(const BaseParameters& b, const std::vector<std::string>& names);

}  // namespace underact::coupling
