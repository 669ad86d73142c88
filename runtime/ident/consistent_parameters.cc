#include "runtime/ident/consistent_parameters.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "runtime/model/kernel_registry.h"
#include "runtime/model/regressor.h"

namespace underact::ident {

namespace {

// The pseudo-inertia's size: 3 planar (x, y, 1), 4 spatial (x, y, z, 1); the log-Cholesky
// parameters of one body: the upper triangle of U, its diagonal as logarithms.
int pseudo_size(bool spatial) { return spatial ? 4 : 3; }
int body_parameters(bool spatial) {
  const int s = pseudo_size(spatial);
  return s * (s + 1) / 2;
}

// One body's inertial parameters (m, h, then zz or xx, xy, xz, yy, yz, zz about the origin)
// from its pseudo-inertia J = [[Sigma, h], [h^T, m]].
void inertial_of(const Eigen::MatrixXd& J, bool spatial, double* x) {
  const int s = pseudo_size(spatial), d = s - 1;
  x[0] = J(d, d);
  for (int a = 0; a < d; ++a) x[1 + a] = J(a, d);
  const Eigen::MatrixXd Sigma = J.topLeftCorner(d, d);
  if (!spatial) {
    x[3] = Sigma.trace();
    return;
  }
  const Eigen::Matrix3d I = Sigma.trace() * Eigen::Matrix3d::Identity() - Sigma;
  x[4] = I(0, 0), x[5] = I(0, 1), x[6] = I(0, 2), x[7] = I(1, 1), x[8] = I(1, 2), x[9] = I(2, 2);
}

// J = U U^T for the log-Cholesky parameters theta (U's upper triangle row by row, the diagonal
// exponentiated).
Eigen::MatrixXd pseudo_inertia(const double* theta, bool spatial) {
  const int s = pseudo_size(spatial);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(s, s);
  int k = 0;
  for (int r = 0; r < s; ++r)
    for (int c = r; c < s; ++c, ++k) U(r, c) = r == c ? std::exp(theta[k]) : theta[k];
  return U * U.transpose();
}

// The log-Cholesky parameters of a positive definite J: U upper triangular with J = U U^T
// (the Cholesky factor of J with rows and columns reversed).
void theta_of(const Eigen::MatrixXd& J, bool spatial, double* theta) {
  const int s = pseudo_size(spatial);
  const Eigen::MatrixXd R = J.reverse();  // rows and columns reversed
  const Eigen::MatrixXd L = R.llt().matrixL();
  const Eigen::MatrixXd U = L.reverse();  // upper triangular, U U^T = J
  int k = 0;
  for (int r = 0; r < s; ++r)
    for (int c = r; c < s; ++c, ++k) theta[k] = r == c ? std::log(U(r, c)) : U(r, c);
}

// One body's pseudo-inertia from its parameters (m, c, I about the COM), made positive
// definite where the prior is degenerate (a point mass, a massless link).
Eigen::MatrixXd prior_pseudo_inertia(const model::Params& p, int i, bool spatial) {
  const int s = pseudo_size(spatial), d = s - 1;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(s, s);
  const double m = std::max(p.mass[i], 1e-3);
  Eigen::VectorXd c(d);
  Eigen::MatrixXd Sigma_c(d, d);
  if (spatial) {
    c = p.com3.col(i);
    const auto& I = p.inertia3.col(i);
    Eigen::Matrix3d Ic;
    Ic << I[0], I[1], I[2], I[1], I[3], I[4], I[2], I[4], I[5];
    Sigma_c = 0.5 * Ic.trace() * Eigen::Matrix3d::Identity() - Ic;
  } else {
    c << p.com[i], p.com_across[i];
    Sigma_c = 0.5 * p.inertia[i] * Eigen::Matrix2d::Identity();  // zz = trace
  }
  // Second moments about the COM kept positive definite (a floor of 1e-6 m kg m^2).
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Sigma_c);
  Sigma_c = eig.eigenvectors() * eig.eigenvalues().cwiseMax(1e-6 * m).asDiagonal() *
            eig.eigenvectors().transpose();
  J.topLeftCorner(d, d) = Sigma_c + m * c * c.transpose();
  J.topRightCorner(d, 1) = m * c;
  J.bottomLeftCorner(1, d) = m * c.transpose();
  J(d, d) = m;
  return J;
}

// Whether one body's inertial parameters (m, h, zz or xx .. zz about the origin) are physically
// consistent: its pseudo-inertia positive definite (planar: m > 0 and zz > |h|^2 / m, the
// second moments about the COM taken isotropic in the plane).
bool physically_consistent(const double* x, bool spatial) {
  const double m = x[0];
  if (!(m > 0)) return false;
  if (!spatial) return x[3] - (x[1] * x[1] + x[2] * x[2]) / m > 0;
  Eigen::Matrix3d I;
  I << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
  J.topRightCorner<3, 1>() << x[1], x[2], x[3];
  J.bottomLeftCorner<1, 3>() << x[1], x[2], x[3];
  J(3, 3) = m;
  return Eigen::LLT<Eigen::Matrix4d>(J).info() == Eigen::Success &&
         Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(J).eigenvalues()[0] > 0;
}

}  // namespace

ConsistentParameters parameters_of(const Eigen::VectorXd& pi, const model::Params& like) {
  ConsistentParameters out;
  out.params = like;
  out.pi = pi;
  const int n = like.dof();
  const bool spatial = like.spatial();
  const int per = model::regressor_columns_per_joint(spatial);
  out.viscous.resize(n);
  out.coulomb.resize(n);
  for (int i = 0; i < n; ++i) {
    const double* x = pi.data() + i * per;
    const double m = x[0];
    out.params.mass[i] = m;
    if (spatial) {
      const Eigen::Vector3d c(x[1] / m, x[2] / m, x[3] / m);
      Eigen::Matrix3d Io;
      Io << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
      const Eigen::Matrix3d Ic =
          Io - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      out.params.com3.col(i) = c;
      out.params.inertia3.col(i) << Ic(0, 0), Ic(0, 1), Ic(0, 2), Ic(1, 1), Ic(1, 2), Ic(2, 2);
    } else {
      const double cx = x[1] / m, cy = x[2] / m;
      out.params.com[i] = cx;
      out.params.com_across[i] = cy;
      out.params.inertia[i] = x[3] - m * (cx * cx + cy * cy);
    }
    out.viscous[i] = x[per - 2];
    out.coulomb[i] = x[per - 1];
  }
  return out;
}

ConsistentParameters consistent_parameters(const coupling::BaseParameters& base,
                                           const Eigen::VectorXd& estimate,
                                           const Eigen::VectorXd& deviation,
                                           const model::Params& prior,
                                           const Eigen::VectorXd& prior_viscous,
                                           const Eigen::VectorXd& prior_coulomb) {
  const int n = prior.dof();
  const bool spatial = prior.spatial();
  const int per = model::regressor_columns_per_joint(spatial), inertial = per - 2;
  const int nb = body_parameters(spatial), P = n * per;
  const int unknowns = n * (nb + 2);  // per joint: its body's theta, then fv, fc
  const Eigen::VectorXd pi0 = model::parameter_vector(prior, prior_viscous, prior_coulomb);
  // Each kind's scale: its largest |prior| over the arm (a floor for the kinds that are zero).
  Eigen::VectorXd scale(P);
  for (int k = 0; k < per; ++k) {
    double s = 0;
    for (int i = 0; i < n; ++i) s = std::max(s, std::abs(pi0[i * per + k]));
    for (int i = 0; i < n; ++i) scale[i * per + k] = s > 0 ? s : 1e-3;
  }
  for (int i = 0; i < n; ++i)  // first moments: across and along alike
    for (int a = 1; a <= (spatial ? 3 : 2); ++a) {
      double s = 0;
      for (int b = 1; b <= (spatial ? 3 : 2); ++b) s = std::max(s, scale[i * per + b]);
      scale[i * per + a] = s;
    }
  // The deviations, floored at 1e-6 of each estimate and 1e-9 of the largest (a noise-free
  // log's are near zero, which would make the problem needlessly stiff).
  const double largest = estimate.cwiseAbs().maxCoeff();
  Eigen::VectorXd sigma(estimate.size());
  for (Eigen::Index j = 0; j < estimate.size(); ++j)
    sigma[j] = std::max({deviation[j], 1e-6 * std::abs(estimate[j]), 1e-9 * largest, 1e-300});
  auto pi_of = [&](const Eigen::VectorXd& theta) {
    Eigen::VectorXd pi(P);
    for (int i = 0; i < n; ++i) {
      const double* t = theta.data() + i * (nb + 2);
      inertial_of(pseudo_inertia(t, spatial), spatial, pi.data() + i * per);
      pi[i * per + inertial] = t[nb];
      pi[i * per + inertial + 1] = t[nb + 1];
    }
    return pi;
  };
  const Eigen::Index b = static_cast<Eigen::Index>(base.base.size());
  // A parameter that is a base parameter by itself (nothing regroups into it: friction, the
  // last link's first moments and inertia) is determined by its estimate: no prior for it.
  Eigen::VectorXd prior_weight = scale.cwiseInverse();
  for (std::size_t j = 0; j < base.base.size(); ++j)
    if (base.beta.row(static_cast<Eigen::Index>(j)).isZero(0.0)) prior_weight[base.base[j]] = 0;
  auto residual = [&](const Eigen::VectorXd& theta) {
    const Eigen::VectorXd pi = pi_of(theta);
    Eigen::VectorXd r(b + P);
    r.head(b) = (base.of(pi) - estimate).cwiseQuotient(sigma);
    r.tail(P) = (pi - pi0).cwiseProduct(prior_weight);
    return r;
  };
  // The same objective in pi is a linear least-squares problem: its solution is the answer
  // where every body of it is physically consistent (the usual case).
  {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(b + P, P);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(b + P);
    for (Eigen::Index j = 0; j < b; ++j) {
      A(j, base.base[static_cast<std::size_t>(j)]) = 1.0 / sigma[j];
      for (std::size_t k = 0; k < base.dependent.size(); ++k)
        A(j, base.dependent[k]) = base.beta(j, static_cast<Eigen::Index>(k)) / sigma[j];
      y[j] = estimate[j] / sigma[j];
    }
    for (int k = 0; k < P; ++k) {
      A(b + k, k) = prior_weight[k];
      y[b + k] = prior_weight[k] * pi0[k];
    }
    const Eigen::VectorXd pi = A.colPivHouseholderQr().solve(y);
    bool consistent = true;
    for (int i = 0; i < n && consistent; ++i)
      consistent = physically_consistent(pi.data() + i * per, spatial);
    if (consistent) {
      ConsistentParameters c = parameters_of(pi, prior);
      c.base_residual = (base.of(pi) - estimate).cwiseQuotient(sigma).cwiseAbs().maxCoeff();
      return c;
    }
  }
  // Else over the log-Cholesky parameters, from the prior's.
  Eigen::VectorXd theta(unknowns);
  for (int i = 0; i < n; ++i) {
    double* t = theta.data() + i * (nb + 2);
    theta_of(prior_pseudo_inertia(prior, i, spatial), spatial, t);
    t[nb] = prior_viscous[i];
    t[nb + 1] = prior_coulomb[i];
  }
  // Levenberg-Marquardt, the Jacobian by central differences; done when a step gains less
  // than 1e-14 of the cost or moves theta by less than 1e-10 of its norm, or no step gains.
  Eigen::VectorXd r = residual(theta);
  double cost = r.squaredNorm(), lambda = 1e-3;
  Eigen::MatrixXd Jac(b + P, unknowns);
  int iterations = 0;
  bool done = false;
  for (; !done && iterations < kMaxConsistentIterations; ++iterations) {
    for (int k = 0; k < unknowns; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(theta[k]));
      Eigen::VectorXd up = theta, down = theta;
      up[k] += h;
      down[k] -= h;
      Jac.col(k) = (residual(up) - residual(down)) / (2 * h);
    }
    const Eigen::MatrixXd A = Jac.transpose() * Jac;
    const Eigen::VectorXd g = Jac.transpose() * r;
    done = true;
    for (int tries = 0; tries < 30; ++tries) {
      Eigen::MatrixXd damped = A;
      damped.diagonal() += lambda * (A.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd step = damped.ldlt().solve(-g);
      const Eigen::VectorXd next = theta + step;
      const Eigen::VectorXd rn = residual(next);
      if (rn.allFinite() && rn.squaredNorm() < cost) {
        const double gain = cost - rn.squaredNorm();
        theta = next;
        r = rn;
        cost = r.squaredNorm();
        lambda = std::max(lambda / 3, 1e-12);
        done = gain <= 1e-14 * (1.0 + cost) || step.norm() <= 1e-10 * (1.0 + theta.norm());
        break;
      }
      lambda *= 4;
    }
  }
  const Eigen::VectorXd pi = pi_of(theta);
  ConsistentParameters c = parameters_of(pi, prior);
  c.iterations = iterations;
  c.converged = done;
  c.base_residual = (base.of(pi) - estimate).cwiseQuotient(sigma).cwiseAbs().maxCoeff();
  return c;
}

}  // namespace underact::ident
