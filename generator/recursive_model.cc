#include "generator/recursive_model.h"

#include <fmt/format.h>

#include <tuple>

namespace underact::gen {

Kinematics forward_kinematics(Builder& B, const ParamExprs& p, const std::vector<ex>& q,
                              Frame frame) {
  const int n = static_cast<int>(q.size());
  Kinematics k;
  k.n = n;
  ex theta = 0;
  ex px = 0, py = 0;
  for (int i = 0; i < n; ++i) {
    // theta_i = theta_(i-1) + a_i q_i + o_i (docs/spec.md, "Frames").
    k.axis.push_back(p.axis[i]);
    k.joint_angle.push_back(p.joint_angle(i, q[i]));
    // In link 1's frame its angle is zero: cos 1, sin 0, and GiNaC folds them away.
    if (i > 0 || frame == Frame::base)
      theta = B.let(fmt::format("th{}", i), theta + k.joint_angle[i]);
    k.c.push_back(B.let(fmt::format("c{}", i), GiNaC::cos(theta)));
    k.s.push_back(B.let(fmt::format("s{}", i), GiNaC::sin(theta)));
    k.px.push_back(px);
    k.py.push_back(py);
    // The COM and the next joint at R(theta_i) (along, across) from joint i; an across offset
    // the spec does not have is an exact zero, and its terms vanish.
    k.pcx.push_back(
        B.let(fmt::format("pcx{}", i), px + p.com[i] * k.c[i] - p.com_across[i] * k.s[i]));
    k.pcy.push_back(
        B.let(fmt::format("pcy{}", i), py + p.com[i] * k.s[i] + p.com_across[i] * k.c[i]));
    px = B.let(fmt::format("px{}", i + 1), px + p.length[i] * k.c[i] - p.length_across[i] * k.s[i]);
    py = B.let(fmt::format("py{}", i + 1), py + p.length[i] * k.s[i] + p.length_across[i] * k.c[i]);
  }
  k.px.push_back(px);
  k.py.push_back(py);
  return k;
}

std::pair<ex, ex> gravity_in_link1(Builder& B, const ParamExprs& p, const ex& q1) {
  if (p.gx.is_zero() && p.gy.is_zero()) return {0, 0};
  const ex theta1 = p.joint_angle(0, q1);
  const ex c = B.let("cq1", GiNaC::cos(theta1)), s = B.let("sq1", GiNaC::sin(theta1));
  return {B.let("gx1", c * p.gx + s * p.gy), B.let("gy1", c * p.gy - s * p.gx)};
}

ExMatrix mass_matrix(Builder& B, const ParamExprs& p, const Kinematics& k) {
  const int n = k.n;
  ExMatrix M(n, n);
  // Composite inertia of links j..n at the origin, from the tip inwards:
  //   mass mc, first moment (hx, hy) = sum m pc, rotational inertia io = sum (I + m |pc|²).
  ex mc = 0, hx = 0, hy = 0, io = 0;
  for (int j = n - 1; j >= 0; --j) {
    const ex mx = B.let(fmt::format("mx{}", j), p.mass[j] * k.pcx[j]);
    const ex my = B.let(fmt::format("my{}", j), p.mass[j] * k.pcy[j]);
    mc = B.let(fmt::format("mc{}", j), mc + p.mass[j]);
    hx = B.let(fmt::format("hx{}", j), hx + mx);
    hy = B.let(fmt::format("hy{}", j), hy + my);
    io = B.let(fmt::format("io{}", j), io + p.inertia[j] + mx * k.pcx[j] + my * k.pcy[j]);
    // w = I^c_j S_j with S_j = a_j (1, py_j, -px_j): the sign a_i a_j is applied to M_ij.
    const ex w0 = B.let(fmt::format("w0_{}", j), io - hy * k.py[j] - hx * k.px[j]);
    const ex w1 = B.let(fmt::format("w1_{}", j), mc * k.py[j] - hy);
    const ex w2 = B.let(fmt::format("w2_{}", j), hx - mc * k.px[j]);
    for (int i = 0; i <= j; ++i) {
      const ex mij = B.let(fmt::format("M{}_{}", i, j),
                           k.axis[i] * k.axis[j] * (w0 + k.py[i] * w1 - k.px[i] * w2));
      M(i, j) = mij;
      M(j, i) = mij;
    }
  }
  return M;
}

namespace {
// Joint i+1's acceleration from joint i's (ax, ay): + alpha z × L - omega² L for the link
// vector L = R(theta_i) (l_i, l_across,i), w2 = omega²; an across length that is an exact zero
// drops out.
std::pair<ex, ex> next_joint_acceleration(Builder& B, const ParamExprs& p, const Kinematics& k,
                                          int i, const ex& w2, const ex& alpha, const ex& ax,
                                          const ex& ay) {
  const ex lw = B.let(fmt::format("lw{}", i), p.length[i] * w2);
  const ex lwy = B.let(fmt::format("lwy{}", i), p.length_across[i] * w2);
  const ex la = B.let(fmt::format("la{}", i), p.length[i] * alpha);
  const ex lay = B.let(fmt::format("lay{}", i), p.length_across[i] * alpha);
  return {B.let(fmt::format("ax{}", i + 1),
                ax - lw * k.c[i] + lwy * k.s[i] - la * k.s[i] - lay * k.c[i]),
          B.let(fmt::format("ay{}", i + 1),
                ay - lw * k.s[i] - lwy * k.c[i] + la * k.c[i] - lay * k.s[i])};
}
}  // namespace

std::vector<ex> bias(Builder& B, const ParamExprs& p, const Kinematics& k,
                     const std::vector<ex>& qd, const ex& gx, const ex& gy) {
  return inverse_dynamics(B, p, k, qd, std::vector<ex>(qd.size(), ex(0)), gx, gy);
}

std::vector<ex> inverse_dynamics(Builder& B, const ParamExprs& p, const Kinematics& k,
                                 const std::vector<ex>& qd, const std::vector<ex>& qdd,
                                 const ex& gx, const ex& gy) {
  const int n = k.n;
  // Forward: angular velocities and accelerations and, with the base accelerating at -g, the
  // accelerations of the joints (a) and the COMs (ac). For u = R(theta_i) (x, y),
  // d²u/dt² = alpha z × u - omega² u: the (along, across) terms below; an across offset that is
  // an exact zero drops out, and so do the alpha terms where qdd is zero (the bias).
  std::vector<ex> acx(n), acy(n), alphas(n);
  ex omega = 0, alpha = 0, ax = -gx, ay = -gy;
  for (int i = 0; i < n; ++i) {
    omega = B.let(fmt::format("om{}", i), omega + k.axis[i] * qd[i]);
    alpha = B.let(fmt::format("al{}", i), alpha + k.axis[i] * qdd[i]);
    alphas[i] = alpha;
    const ex w2 = B.let(fmt::format("omsq{}", i), omega * omega);
    const ex lcw = B.let(fmt::format("lcw{}", i), p.com[i] * w2);
    const ex lcwy = B.let(fmt::format("lcwy{}", i), p.com_across[i] * w2);
    const ex lca = B.let(fmt::format("lca{}", i), p.com[i] * alpha);
    const ex lcay = B.let(fmt::format("lcay{}", i), p.com_across[i] * alpha);
    acx[i] = B.let(fmt::format("acx{}", i),
                   ax - lcw * k.c[i] + lcwy * k.s[i] - lca * k.s[i] - lcay * k.c[i]);
    acy[i] = B.let(fmt::format("acy{}", i),
                   ay - lcw * k.s[i] - lcwy * k.c[i] + lca * k.c[i] - lcay * k.s[i]);
    if (i + 1 < n) std::tie(ax, ay) = next_joint_acceleration(B, p, k, i, w2, alpha, ax, ay);
  }
  // Backward: force (fx, fy) and moment nz of link i-1 on link i at joint i; b_i is the moment
  // about joint i's axis, a_i nz (the generalised force conjugate to q_i).
  std::vector<ex> b(n);
  ex fx = 0, fy = 0, nz = 0;
  for (int i = n - 1; i >= 0; --i) {
    const ex mx = B.let(fmt::format("fix{}", i), p.mass[i] * acx[i]);
    const ex my = B.let(fmt::format("fiy{}", i), p.mass[i] * acy[i]);
    // Moment about joint i of the inertial force at the COM and of the force at joint i+1:
    // (R (x, y)) × f = x (c fy - s fx) - y (s fy + c fx).
    const ex arm_c =
        p.com[i] * (k.c[i] * my - k.s[i] * mx) - p.com_across[i] * (k.s[i] * my + k.c[i] * mx);
    const ex arm_l = p.length[i] * (k.c[i] * fy - k.s[i] * fx) -
                     p.length_across[i] * (k.s[i] * fy + k.c[i] * fx);
    // The link's rotational inertia about its COM, I_i alpha_i (zero in the bias).
    nz = B.let(fmt::format("nz{}", i), nz + arm_c + arm_l + p.inertia[i] * alphas[i]);
    fx = B.let(fmt::format("fx{}", i), fx + mx);
    fy = B.let(fmt::format("fy{}", i), fy + my);
    b[i] = k.axis[i] * nz;
  }
  return b;
}

std::vector<ex> linear_inverse_dynamics(Builder& B, const ParamExprs& p, const Kinematics& k,
                                        const std::vector<LinearBody>& bodies,
                                        const std::vector<ex>& qd, const std::vector<ex>& qdd,
                                        const ex& gx, const ex& gy) {
  const int n = k.n;
  // Forward: as inverse_dynamics(), the joints' accelerations (ax, ay) only (no COM).
  std::vector<ex> axs(n), ays(n), omegas(n), alphas(n);
  ex omega = 0, alpha = 0, ax = -gx, ay = -gy;
  for (int i = 0; i < n; ++i) {
    omega = B.let(fmt::format("om{}", i), omega + k.axis[i] * qd[i]);
    alpha = B.let(fmt::format("al{}", i), alpha + k.axis[i] * qdd[i]);
    omegas[i] = omega;
    alphas[i] = alpha;
    axs[i] = ax;
    ays[i] = ay;
    if (i + 1 < n) {
      const ex w2 = B.let(fmt::format("omsq{}", i), omega * omega);
      std::tie(ax, ay) = next_joint_acceleration(B, p, k, i, w2, alpha, ax, ay);
    }
  }
  // Backward: force (fx, fy) and moment nz of link i-1 on link i at joint i.
  std::vector<ex> tau(n);
  ex fx = 0, fy = 0, nz = 0;
  for (int i = n - 1; i >= 0; --i) {
    const LinearBody& body = bodies[static_cast<std::size_t>(i)];
    // h in the frame of k: R(theta_i) (hx, hy).
    const ex hwx = B.let(fmt::format("hwx{}", i), body.hx * k.c[i] - body.hy * k.s[i]);
    const ex hwy = B.let(fmt::format("hwy{}", i), body.hx * k.s[i] + body.hy * k.c[i]);
    const ex w2 = omegas[i] * omegas[i];
    // The inertial force m a_i + alpha z × h - omega² h and its moment about joint i,
    // zz alpha + h × a_i.
    const ex mx = B.let(fmt::format("fix{}", i), body.m * axs[i] - alphas[i] * hwy - w2 * hwx);
    const ex my = B.let(fmt::format("fiy{}", i), body.m * ays[i] + alphas[i] * hwx - w2 * hwy);
    const ex moment = body.zz * alphas[i] + hwx * ays[i] - hwy * axs[i];
    const ex arm_l = p.length[i] * (k.c[i] * fy - k.s[i] * fx) -
                     p.length_across[i] * (k.s[i] * fy + k.c[i] * fx);
    nz = B.let(fmt::format("nz{}", i), nz + moment + arm_l);
    fx = B.let(fmt::format("fx{}", i), fx + mx);
    fy = B.let(fmt::format("fy{}", i), fy + my);
    tau[i] = k.axis[i] * nz;
  }
  return tau;
}

std::vector<ex> tip(const Kinematics& k) {
  ex phi = 0;  // theta_n
  for (const auto& angle : k.joint_angle) phi += angle;
  return {k.px[k.n], k.py[k.n], phi};
}

ExMatrix jacobian(const Kinematics& k) {
  ExMatrix J(3, k.n);
  for (int j = 0; j < k.n; ++j) {
    J(0, j) = k.axis[j] * (k.py[j] - k.py[k.n]);
    J(1, j) = k.axis[j] * (k.px[k.n] - k.px[j]);
    J(2, j) = k.axis[j];
  }
  return J;
}

std::vector<ex> jacobian_dot_qd(Builder& B, const ParamExprs& p, const Kinematics& k,
                                const std::vector<ex>& qd) {
  ex omega = 0, ax = 0, ay = 0;
  for (int i = 0; i < k.n; ++i) {
    omega = B.let(fmt::format("om{}", i), omega + k.axis[i] * qd[i]);
    const ex lw = B.let(fmt::format("lw{}", i), p.length[i] * (omega * omega));
    const ex lwy = B.let(fmt::format("lwy{}", i), p.length_across[i] * (omega * omega));
    ax = B.let(fmt::format("jax{}", i), ax - lw * k.c[i] + lwy * k.s[i]);
    ay = B.let(fmt::format("jay{}", i), ay - lw * k.s[i] - lwy * k.c[i]);
  }
  return {ax, ay, 0};
}

}  // namespace underact::gen
