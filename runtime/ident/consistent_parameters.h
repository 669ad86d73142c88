// A full, physically consistent parameter set from identified base parameters
// (docs/identification.md, "A full parameter set"): the base parameters fix only combinations
// of pi, so the full set is chosen nearest the spec's (a maximum a posteriori estimate with the
// spec as the prior) among sets whose every body is physically consistent.
//
// Each body is parametrised by the log-Cholesky factor of its pseudo-inertia (Rucker and
// Wensing, "Smooth parameterization of rigid-body inertia", IEEE RA-L 2022): J = U U^T with U
// upper triangular, its diagonal exponentials, J = [[Sigma, h], [h^T, m]] (Sigma the second
// moments about the link frame's origin, h = m c), so that every parameter vector is a body of
// positive mass, positive definite inertia and, in space, inertias within the triangle
// inequality (J positive definite is exactly that: Wensing, Kim and Slotine 2017); a planar
// body's J is 3 x 3 (the plane's second moments, zz = Sigma_xx + Sigma_yy). Levenberg-Marquardt
// then minimises
//   sum_j ((pi_b(pi)_j - estimate_j) / deviation_j)^2 + sum_k ((pi_k - prior_k) / scale_k)^2,
// the first sum the identification's (its standard deviations, floored at 1e-6 of each estimate
// and 1e-9 of the largest), the second the distance to the spec's parameters (scale_k: the
// largest |prior| of that kind of parameter over the arm; a link's first moments share one)
// over the parameters the base parameters do not determine alone (not for one that is a base
// parameter by itself, as friction is). In pi that objective is a linear least-squares problem;
// its solution is taken where every body of it is consistent (the usual case: iterations 0),
// else Levenberg-Marquardt minimises it over the log-Cholesky parameters from the spec's.
#pragma once

#include <Eigen/Core>

#include "runtime/coupling/base_parameters.h"
#include "runtime/model/params.h"

namespace underact::ident {

struct ConsistentParameters {
  model::Params params;      ///< the full set: masses, COMs, inertias (about the COM)
  Eigen::VectorXd viscous;   ///< per joint
  Eigen::VectorXd coulomb;   ///< per joint
  Eigen::VectorXd pi;        ///< its parameter vector (regressor.h)
  double base_residual = 0;  ///< max_j |pi_b(pi)_j - estimate_j| / deviation_j
  int iterations = 0;        ///< Levenberg-Marquardt's (0: the linear solution was consistent)
  /// false where Levenberg-Marquardt stopped at kMaxConsistentIterations before its step or its
  /// gain became negligible: the set is still consistent (every log-Cholesky value is), but
  /// may not be the nearest, and base_residual says how well it reproduces the estimate.
  bool converged = true;
};

/// Levenberg-Marquardt's cap on iterations.
inline constexpr int kMaxConsistentIterations = 500;

/// The full set nearest `prior` (with the friction `prior_viscous`, `prior_coulomb`) whose
/// base parameters are `estimate` within its `deviation` (both dim base.base), every body
/// physically consistent, by the method above. The geometry and gravity are `prior`'s.
ConsistentParameters consistent_parameters(const coupling::BaseParameters& base,
                                           const Eigen::VectorXd& estimate,
                                           const Eigen::VectorXd& deviation,
                                           const model::Params& prior,
                                           const Eigen::VectorXd& prior_viscous,
                                           const Eigen::VectorXd& prior_coulomb);

/// The parameters of pi (regressor.h's layout) on `like`'s geometry: c = h / m, the inertia
/// moved from the link frame's origin to the COM, and the friction. m must be > 0.
ConsistentParameters parameters_of(const Eigen::VectorXd& pi, const model::Params& like);

}  // namespace underact::ident
