#include "runtime/model/regressor.h"

#include <algorithm>

#include "description/rigid_body.h"
#include "runtime/model/kernel_registry.h"

namespace underact::model {

Eigen::VectorXd parameter_vector(const Params& p, const Eigen::VectorXd& viscous,
                                 const Eigen::VectorXd& coulomb) {
  const int n = p.dof(), per = regressor_columns_per_joint(p.spatial());
  Eigen::VectorXd pi(n * per);
  for (int i = 0; i < n; ++i) {
    double* x = pi.data() + i * per;
    const double m = p.mass[i];
    x[0] = m;
    if (p.spatial()) {  // the linear form the generated kernels take, too
      const auto c = p.com3.col(i);
      const auto I = p.inertia3.col(i);  // xx, xy, xz, yy, yz, zz about the COM
      const description::LinearInertia l =
          description::linear_inertia(m, {c[0], c[1], c[2]}, {I[0], I[1], I[2], I[3], I[4], I[5]});
      std::copy(l.first_moment.begin(), l.first_moment.end(), x + 1);
      std::copy(l.origin_inertia.begin(), l.origin_inertia.end(), x + 4);
    } else {
      const double cx = p.com[i], cy = p.com_across[i];
      x[1] = m * cx;
      x[2] = m * cy;
      x[3] = p.inertia[i] + m * (cx * cx + cy * cy);
    }
    x[per - 2] = viscous[i];
    x[per - 1] = coulomb[i];
  }
  return pi;
}

RegressorData::RegressorData(const Params& p)
    : unit(p), model(p.dof()), tau(p.dof()), m_col(p.dof()), inertia_cols(p.dof(), 6) {}

void regressor(const Params& p, RegressorData& d, const VecRef& q, const VecRef& qd,
               const VecRef& qdd, Eigen::Ref<Eigen::MatrixXd> Y) {
  const int n = p.dof();
  const bool spatial = p.spatial();
  const int per = regressor_columns_per_joint(spatial);
  Params& u = d.unit;
  // p's geometry and gravity; no body yet (same sizes: copies without allocating).
  u.length = p.length;
  u.length_across = p.length_across;
  u.zero_offset = p.zero_offset;
  u.gravity = p.gravity;
  u.gravity3 = p.gravity3;
  u.mass.setZero();
  u.inertia.setZero();
  u.com.setZero();
  u.com_across.setZero();
  if (spatial) {
    u.com3.setZero();
    u.inertia3.setZero();
  }
  Y.setZero();
  auto tau = [&](Eigen::Ref<Eigen::VectorXd> out) {
    inverse_dynamics(u, d.model, q, qd, qdd, out);
  };
  for (int k = 0; k < n; ++k) {
    const int c0 = k * per;
    // The mass at the origin.
    u.mass[k] = 1.0;
    tau(d.m_col);
    Y.col(c0) = d.m_col;
    u.mass[k] = 0.0;
    // The inertia entries about the origin (massless: where the COM is does not matter).
    const int inertias = spatial ? 6 : 1;
    for (int e = 0; e < inertias; ++e) {
      if (spatial)
        u.inertia3(e, k) = 1.0;
      else
        u.inertia[k] = 1.0;
      tau(d.inertia_cols.col(e));
      if (spatial)
        u.inertia3(e, k) = 0.0;
      else
        u.inertia[k] = 0.0;
    }
    Y.block(0, c0 + 1 + (spatial ? 3 : 2), n, inertias) = d.inertia_cols.leftCols(inertias);
    // The first moments: a unit mass at a unit offset along axis a is (m, h, I_o) = (1, e_a,
    // 1 - e_a e_a^T); its torque less the mass's and those inertias' is h_a's column.
    u.mass[k] = 1.0;
    for (int a = 0; a < (spatial ? 3 : 2); ++a) {
      if (spatial)
        u.com3(a, k) = 1.0;
      else
        (a == 0 ? u.com : u.com_across)[k] = 1.0;
      tau(d.tau);
      d.tau -= d.m_col;
      if (spatial) {
        // The diagonal entries xx, yy, zz are inertia3's rows 0, 3, 5.
        constexpr int kDiagonal[] = {0, 3, 5};
        for (int b = 0; b < 3; ++b)
          if (b != a) d.tau -= d.inertia_cols.col(kDiagonal[b]);
        u.com3(a, k) = 0.0;
      } else {
        d.tau -= d.inertia_cols.col(0);
        (a == 0 ? u.com : u.com_across)[k] = 0.0;
      }
      Y.col(c0 + 1 + a) = d.tau;
    }
    u.mass[k] = 0.0;
    // Friction: f_k = fv_k qd_k + fc_k sign(qd_k).
    Y(k, c0 + per - 2) = qd[k];
    Y(k, c0 + per - 1) = qd[k] > 0.0 ? 1.0 : qd[k] < 0.0 ? -1.0 : 0.0;
  }
}

}  // namespace underact::model
