#include "generator/kernels.h"

#include <fmt/format.h>

#include <stdexcept>

#include "generator/articulated_bodies.h"
#include "generator/differentiate.h"
#include "generator/functions.h"
#include "generator/lagrangian.h"
#include "generator/recursive_model.h"
#include "generator/spatial_recursive_model.h"
#include "generator/torque_laws.h"
#include "runtime/model/kernel_registry.h"

namespace underact::gen {

namespace {

Kernel make_kernel(std::string name, std::string summary, std::vector<Array> inputs, Builder& B,
                   std::vector<Array> outputs, bool status) {
  Kernel k;
  k.name = std::move(name);
  k.summary = std::move(summary);
  k.inputs = std::move(inputs);
  k.body = B.take();
  k.outputs = std::move(outputs);
  k.returns_status = status;
  return k;
}

std::vector<ex> flatten(const ExMatrix& m) { return m.data; }

// M and b from kinematics in link 1's frame (M does not depend on q_1; b's gravity is rotated).
struct Dynamics {
  ExMatrix M;
  std::vector<ex> b;
};
Dynamics dynamics(Builder& B, const ModelSymbols& sym, const std::vector<ex>& qd, bool with_M,
                  bool with_b) {
  Dynamics d;
  if (sym.spatial) {  // in link frames: M never uses joint 1's rotation
    const SpatialJoints k = spatial_joints(B, sym.params, sym.q);
    if (with_M) d.M = spatial_mass_matrix(B, sym.params, k);
    if (with_b) d.b = spatial_bias(B, sym.params, k, qd);
    return d;
  }
  const Kinematics k = forward_kinematics(B, sym.params, sym.q, Frame::link1);
  if (with_M) d.M = mass_matrix(B, sym.params, k);
  if (with_b) {
    const auto [gx, gy] = gravity_in_link1(B, sym.params, sym.q[0]);
    d.b = bias(B, sym.params, k, qd, gx, gy);
  }
  return d;
}

// tau = M(q) qdd + b(q, qd) of eq. (1) by Newton–Euler at the accelerations qdd, with its own
// kinematics (so that differentiate() from here on sees every statement that reads q), in the
// frames of dynamics(); and d tau / dq, d tau / dqd at fixed qdd (symbols, or temporaries bound
// before: constants to the derivative), forward-mode through the recursion.
struct TorqueJacobians {
  ExMatrix dq, dqd;
};
TorqueJacobians inverse_dynamics_jacobians(Builder& B, const ModelSymbols& sym,
                                           const std::vector<ex>& qdd) {
  const std::size_t first = B.statements().size();
  std::vector<ex> tau;
  if (sym.spatial) {
    tau =
        spatial_inverse_dynamics(B, sym.params, spatial_joints(B, sym.params, sym.q), sym.qd, qdd);
  } else {
    const Kinematics k = forward_kinematics(B, sym.params, sym.q, Frame::link1);
    const auto [gx, gy] = gravity_in_link1(B, sym.params, sym.q[0]);
    tau = inverse_dynamics(B, sym.params, k, sym.qd, qdd, gx, gy);
  }
  std::vector<ex> wrt = sym.q;
  wrt.insert(wrt.end(), sym.qd.begin(), sym.qd.end());
  const ExMatrix J = jacobian_of(B, differentiate(B, first, wrt), tau, "dtau");
  const int n = sym.n;
  TorqueJacobians t{ExMatrix(n, n), ExMatrix(n, n)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.dq(i, j) = J(i, j);
      t.dqd(i, j) = J(i, n + j);
    }
  return t;
}

// sign(x): 1, -1, or 0 at 0 (the Coulomb column of the regressor).
ex sign_of(const ex& x) { return ifgt(x, 0, 1, ifgt(0, x, -1, 0)); }

}  // namespace

ExMatrix derive_regressor(Builder& B, const ModelSymbols& sym) {
  const int n = sym.n, per = model::regressor_columns_per_joint(sym.spatial);
  // The bodies' parameters as fresh symbols (not runtime inputs: differentiation directions,
  // gone from the result because tau is linear in them), in pi's order.
  ParamExprs p = sym.params;
  std::vector<ex> pi;
  std::vector<LinearBody> bodies;
  auto fresh = [&](const std::string& name, int i) {
    const ex s = symbol(fmt::format("pi_{}{}", name, i + 1));
    pi.push_back(s);
    return s;
  };
  if (sym.spatial) {  // in place of the kernels' parameter symbols (or the baked numbers)
    p.first_moment3.assign(static_cast<std::size_t>(n), {});
    p.origin_inertia3.assign(static_cast<std::size_t>(n), {});
  }
  for (int i = 0; i < n; ++i) {
    p.mass[i] = fresh("m", i);
    if (sym.spatial) {
      p.first_moment3[i] = {fresh("mx", i), fresh("my", i), fresh("mz", i)};
      p.origin_inertia3[i] = {fresh("xx", i), fresh("xy", i), fresh("xz", i),
                              fresh("yy", i), fresh("yz", i), fresh("zz", i)};
    } else {
      const ex hx = fresh("mx", i), hy = fresh("my", i), zz = fresh("zz", i);
      bodies.push_back({p.mass[i], hx, hy, zz});
    }
  }
  const std::size_t first = B.statements().size();
  std::vector<ex> tau;
  if (sym.spatial) {
    tau = spatial_inverse_dynamics(B, p, spatial_joints(B, p, sym.q), sym.qd, sym.qdd);
  } else {
    const Kinematics k = forward_kinematics(B, p, sym.q, Frame::link1);
    const auto [gx, gy] = gravity_in_link1(B, p, sym.q[0]);
    tau = linear_inverse_dynamics(B, p, k, bodies, sym.qd, sym.qdd, gx, gy);
  }
  // d tau / d pi_k, forward mode: the tangents of a program linear in pi read only what does
  // not depend on pi (the kinematics), so the program that computes tau itself is dead code.
  const ExMatrix J = jacobian_of(B, differentiate(B, first, pi), tau, "Y");
  const int inertial = model::inertial_parameters_per_body(sym.spatial);
  ExMatrix Y(n, n * per);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      for (int c = 0; c < inertial; ++c) Y(i, k * per + c) = J(i, k * inertial + c);
      if (i == k) {  // friction: fv_i qd_i + fc_i sign(qd_i)
        Y(i, k * per + inertial) = sym.qd[i];
        Y(i, k * per + inertial + 1) = B.let("sgn", sign_of(sym.qd[i]));
      }
    }
  return Y;
}

ExMatrix derive_mass_matrix(Builder& B, const ModelSymbols& sym) {
  return dynamics(B, sym, sym.qd, true, false).M;
}

std::vector<Kernel> derive_kernels(const description::RobotSpec& spec, const ModelSymbols& sym,
                                   ForwardDynamics fd, bool derivatives, bool regressor) {
  const ParamExprs& p = sym.params;
  const Array q{"q", sym.q}, qd{"qd", sym.qd};
  std::vector<Kernel> ks;
  {
    Builder B;
    const ExMatrix M = derive_mass_matrix(B, sym);
    ks.push_back(make_kernel("mass_matrix", "M(q), eq. (1): composite rigid bodies", {q}, B,
                             {{"M", flatten(M)}}, false));
  }
  {
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, false, true);
    ks.push_back(make_kernel("bias",
                             "b(q, qd) of eq. (1): Coriolis, centrifugal and gravity torques "
                             "(Newton-Euler at qdd = 0)",
                             {q, qd}, B, {{"b", d.b}}, false));
  }
  {
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, true, true);
    ks.push_back(make_kernel("dynamics",
                             "M(q) and b(q, qd) of eq. (1) together, sharing their work", {q, qd},
                             B, {{"M", flatten(d.M)}, {"b", d.b}}, false));
  }
  if (fd != ForwardDynamics::aba) {
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, true, true);
    ks.push_back(make_kernel("forward_dynamics",
                             "qdd = M^-1 (tau - b) of eq. (1), by an LDL^T factorisation of M",
                             {q, qd, {"tau", sym.tau}}, B,
                             {{"qdd", forward_dynamics_law(B, d.M, d.b, sym.tau)}}, false));
    ks.back().method = "LDL^T";
  }
  if (fd != ForwardDynamics::ldlt) {  // the articulated bodies
    Builder B;
    const auto qdd = sym.spatial ? spatial_articulated_body_forward_dynamics(
                                       B, p, spatial_joints(B, p, sym.q), sym.qd, sym.tau)
                                 : articulated_body_forward_dynamics(B, p, sym.q, sym.qd, sym.tau);
    ks.push_back(make_kernel("forward_dynamics",
                             "qdd = M^-1 (tau - b) of eq. (1), by the articulated-body algorithm "
                             "(Featherstone 2008, Table 7.1)",
                             {q, qd, {"tau", sym.tau}}, B, {{"qdd", qdd}}, false));
    ks.back().method = "ABA";
  }
  {
    Builder B;
    std::vector<ex> qd_locked = sym.qd;  // every passive joint braked: at rest
    for (int j : spec.passive_joints()) qd_locked[static_cast<std::size_t>(j)] = 0;
    const Dynamics d = dynamics(B, sym, qd_locked, true, true);
    const auto act = spec.actuated_joints(), pas = spec.passive_joints();
    const int r = static_cast<int>(act.size()), np = static_cast<int>(pas.size());
    ExMatrix Maa(r, r);
    std::vector<ex> ba(r), tau_a(r);
    for (int i = 0; i < r; ++i) {
      ba[i] = d.b[act[i]];
      tau_a[i] = sym.tau[act[i]];
      for (int j = 0; j < r; ++j) Maa(i, j) = d.M(act[i], act[j]);
    }
    const std::vector<ex> qa_dd = forward_dynamics_law(B, Maa, ba, tau_a);
    // The brakes' holding torques: the second line of eq. (2) with qp_dd = 0,
    // hold = M_pa qa_dd + b_p - tau_p.
    std::vector<ex> hold(np);
    for (int k = 0; k < np; ++k) {
      ex s = d.b[pas[k]] - sym.tau[pas[k]];
      for (int j = 0; j < r; ++j) s += d.M(pas[k], act[j]) * qa_dd[j];
      hold[k] = s;
    }
    ks.push_back(make_kernel("braked_forward_dynamics",
                             "qa_dd = M_aa^-1 (tau_a - b_a), eq. (21) solved, and the brakes' "
                             "holding torques: the arm with every passive joint braked",
                             {q, qd, {"tau", sym.tau}}, B, {{"qa_dd", qa_dd}, {"hold", hold}},
                             false));
  }
  if (sym.spatial) {
    auto tip_of = [&](Builder& B) { return spatial_tip(B, p, spatial_joints(B, p, sym.q)); };
    {
      Builder B;
      const SpatialTip t = tip_of(B);
      ks.push_back(make_kernel("tip", "the tip's position (x, y, z) in the base frame", {q}, B,
                               {{"x", {t.x.begin(), t.x.end()}}}, false));
    }
    {
      Builder B;
      const SpatialTip t = tip_of(B);
      ks.push_back(make_kernel("tip_rotation", "the tip frame's rotation in the base frame", {q}, B,
                               {{"R", {t.R.begin(), t.R.end()}}}, false));
    }
    {
      Builder B;
      const SpatialTip t = tip_of(B);
      ks.push_back(make_kernel("jacobian",
                               "J(q), eq. (7), 6 x n: the tip's linear then angular velocity", {q},
                               B, {{"J", flatten(spatial_jacobian(p, t))}}, false));
    }
    {
      Builder B;
      const SpatialTip t = tip_of(B);
      ks.push_back(make_kernel(
          "jacobian_dot_qd", "Jdot(q, qd) qd, the velocity term of eq. (8): linear, angular",
          {q, qd}, B, {{"a", spatial_jacobian_dot_qd(B, p, t, sym.qd)}}, false));
    }
  } else {
    {
      Builder B;
      const Kinematics k = forward_kinematics(B, p, sym.q);
      ks.push_back(make_kernel("tip", "the tip's task coordinates (x, y, phi)", {q}, B,
                               {{"x", tip(k)}}, false));
    }
    {
      Builder B;
      const Kinematics k = forward_kinematics(B, p, sym.q);
      ks.push_back(make_kernel("jacobian", "J(q), eq. (7): xd = J qd, rows (x, y, phi)", {q}, B,
                               {{"J", flatten(jacobian(k))}}, false));
    }
    {
      Builder B;
      const Kinematics k = forward_kinematics(B, p, sym.q);
      ks.push_back(make_kernel("jacobian_dot_qd", "Jdot(q, qd) qd, the velocity term of eq. (8)",
                               {q, qd}, B, {{"a", jacobian_dot_qd(B, p, k, sym.qd)}}, false));
    }
  }
  {
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, true, true);
    const auto tau = joint_torque_law(B, spec, d.M, d.b, sym.qc_dd);
    ks.push_back(make_kernel("joint_torque", "tau_a of eq. (20), qdrive_dd from eq. (17)",
                             {q, qd, {"qc_dd", sym.qc_dd}}, B, {{"tau_a", tau}}, true));
  }
  {
    Builder B;
    std::vector<ex> qd_locked = sym.qd;  // braked passive joints: velocities taken as zero
    for (int j : spec.passive_joints()) qd_locked[static_cast<std::size_t>(j)] = 0;
    const Dynamics d = dynamics(B, sym, qd_locked, true, true);
    const auto tau = braked_torque_law(spec, d.M, d.b, sym.qa_dd);
    ks.push_back(make_kernel("braked_torque", "tau_a of eq. (21), passive joints braked",
                             {q, qd, {"qa_dd", sym.qa_dd}}, B, {{"tau_a", tau}}, true));
  }
  if (spec.has_cartesian()) {
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, true, true);
    ExMatrix J;
    std::vector<ex> a;
    if (sym.spatial) {  // x_a among J's 6 rows: the tip's linear velocity, then its angular
      const SpatialTip t = spatial_tip(B, p, spatial_joints(B, p, sym.q));
      J = spatial_jacobian(p, t);
      a = spatial_jacobian_dot_qd(B, p, t, sym.qd);
    } else {
      const Kinematics k = forward_kinematics(B, p, sym.q);
      J = jacobian(k);
      a = jacobian_dot_qd(B, p, k, sym.qd);
    }
    const auto tau = cartesian_torque_law(B, spec, d.M, d.b, J, a, sym.xa_dd);
    ks.push_back(make_kernel("cartesian_torque", "tau_a of eq. (12), K = J^-1 of eq. (8)",
                             {q, qd, {"xa_dd", sym.xa_dd}}, B, {{"tau_a", tau}}, true));
  }
  auto with_regressor = [&]() {
    if (!regressor) return;
    Builder B;
    const ExMatrix Y = derive_regressor(B, sym);
    ks.push_back(make_kernel("regressor",
                             "Y(q, qd, qdd) with tau = Y pi, eq. (1) with friction: Newton-Euler "
                             "linear in the parameters, differentiated in them",
                             {q, qd, {"qdd", sym.qdd}}, B, {{"Y", flatten(Y)}}, false));
  };
  if (!derivatives) {
    with_regressor();
    return ks;
  }
  {
    Builder B;
    const TorqueJacobians t = inverse_dynamics_jacobians(B, sym, sym.qdd);
    ks.push_back(make_kernel("inverse_dynamics_derivatives",
                             "d tau / dq and d tau / dqd of tau = M(q) qdd + b(q, qd), eq. (1): "
                             "Newton-Euler differentiated forward through its recursion",
                             {q, qd, {"qdd", sym.qdd}}, B,
                             {{"dtau_dq", flatten(t.dq)}, {"dtau_dqd", flatten(t.dqd)}}, false));
  }
  {
    // d qdd / dx = -M^-1 d tau / dx at qdd = M^-1 (tau - b), eq. (1) solved: tau held fixed,
    // M(q) qdd(q, qd) + b(q, qd) = tau differentiated (the identity Pinocchio's derivatives use).
    Builder B;
    const Dynamics d = dynamics(B, sym, sym.qd, true, true);
    const Ldlt f = ldlt(B, d.M);
    std::vector<ex> rhs(sym.n);
    for (int i = 0; i < sym.n; ++i) rhs[i] = sym.tau[i] - d.b[i];
    const std::vector<ex> qdd = ldlt_solve(B, f, rhs);
    const ExMatrix Minv = ldlt_inverse(B, f);
    const TorqueJacobians t = inverse_dynamics_jacobians(B, sym, qdd);
    const int n = sym.n;
    ExMatrix dq(n, n), dqd(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        ex sq = 0, sqd = 0;
        for (int k = 0; k < n; ++k) {
          sq -= Minv(i, k) * t.dq(k, j);
          sqd -= Minv(i, k) * t.dqd(k, j);
        }
        dq(i, j) = B.let("dqdd_dq", sq);
        dqd(i, j) = B.let("dqdd_dqd", sqd);
      }
    ks.push_back(make_kernel(
        "forward_dynamics_derivatives",
        "d qdd / dq, d qdd / dqd and M^-1 = d qdd / d tau of qdd = M^-1 (tau - "
        "b), eq. (1) solved by LDL^T: -M^-1 times the inverse dynamics' "
        "derivatives at that qdd",
        {q, qd, {"tau", sym.tau}}, B,
        {{"dqdd_dq", flatten(dq)}, {"dqdd_dqd", flatten(dqd)}, {"Minv", flatten(Minv)}}, false));
  }
  with_regressor();
  return ks;
}

void check_against_registry(const description::RobotSpec& spec, const std::vector<Kernel>& kernels,
                            bool derivatives, bool regressor) {
  std::size_t i = 0;
  for (const model::KernelInfo& e : model::kKernels) {
    if (!model::kernel_available(e, spec.spatial, spec.has_cartesian(), derivatives, regressor))
      continue;
    if (i == kernels.size() || kernels[i].name != e.name)
      throw std::logic_error(fmt::format("kernel {} of the registry: {} derived in its place",
                                         e.name, i == kernels.size() ? "none" : kernels[i].name));
    const Kernel& k = kernels[i++];
    auto names = [](const std::vector<Array>& arrays) {
      std::string s;
      for (const Array& a : arrays) s += (s.empty() ? "" : " ") + a.name;
      return s;
    };
    if (names(k.inputs) != e.inputs || names(k.outputs) != e.outputs ||
        k.returns_status != e.status)
      throw std::logic_error(fmt::format(
          "kernel {}: derived with inputs '{}', outputs '{}'{}; the registry has '{}', '{}'{}",
          e.name, names(k.inputs), names(k.outputs), k.returns_status ? " and a status" : "",
          e.inputs, e.outputs, e.status ? " and a status" : ""));
  }
  if (i != kernels.size())
    throw std::logic_error(fmt::format("kernel {}: derived, not in the registry", kernels[i].name));
}

std::vector<Kernel> derive_lagrangian_kernels(const ModelSymbols& sym) {
  const LagrangianModel L = lagrangian_model(sym.params, sym.q, sym.qd);
  std::vector<ex> b(L.b.size());
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = L.b[i].expand();
  const Array q{"q", sym.q}, qd{"qd", sym.qd};
  Builder none;
  return {make_kernel("mass_matrix", "M(q), eq. (1): Lagrangian, M = d²T/dqd²", {q}, none,
                      {{"M", flatten(L.M)}}, false),
          make_kernel("bias", "b(q, qd) of eq. (1): Lagrangian, Euler-Lagrange at qdd = 0", {q, qd},
                      none, {{"b", b}}, false),
          make_kernel("dynamics", "M(q) and b(q, qd) of eq. (1): Lagrangian", {q, qd}, none,
                      {{"M", flatten(L.M)}, {"b", b}}, false)};
}

}  // namespace underact::gen
