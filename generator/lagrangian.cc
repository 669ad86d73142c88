#include "generator/lagrangian.h"

#include <map>

namespace underact::gen {

namespace {
GiNaC::symbol as_symbol(const ex& e) { return GiNaC::ex_to<GiNaC::symbol>(e); }
}  // namespace

std::vector<ex> euler_lagrange_bias(const ex& T, const ex& V, const std::vector<ex>& q,
                                    const std::vector<ex>& qd) {
  const std::size_t n = q.size();
  std::vector<ex> b(n);
  for (std::size_t j = 0; j < n; ++j) {
    const ex dT_dqd = T.diff(as_symbol(qd[j]));
    ex bj = 0;
    for (std::size_t k = 0; k < n; ++k) bj += dT_dqd.diff(as_symbol(q[k])) * qd[k];
    b[j] = bj - T.diff(as_symbol(q[j])) + V.diff(as_symbol(q[j]));
  }
  return b;
}

LagrangianModel lagrangian_model(const ParamExprs& p, const std::vector<ex>& q,
                                 const std::vector<ex>& qd) {
  const int n = static_cast<int>(q.size());
  LagrangianModel L;
  // Positions of the COMs and the tip; velocities by the chain rule.
  ex theta = 0, jx = 0, jy = 0, omega = 0;
  ex T = 0, V = 0;
  auto velocity = [&](const ex& pos) {
    ex v = 0;
    for (int k = 0; k < n; ++k) v += pos.diff(as_symbol(q[k])) * qd[k];
    return v;
  };
  for (int i = 0; i < n; ++i) {
    theta += q[i];
    omega += qd[i];
    const ex cx = jx + p.com[i] * GiNaC::cos(theta);
    const ex cy = jy + p.com[i] * GiNaC::sin(theta);
    const ex vx = velocity(cx), vy = velocity(cy);
    T += p.mass[i] * (vx * vx + vy * vy) / 2 + p.inertia[i] * omega * omega / 2;
    V -= p.mass[i] * (p.gx * cx + p.gy * cy);
    jx += p.length[i] * GiNaC::cos(theta);
    jy += p.length[i] * GiNaC::sin(theta);
  }
  L.T = T;
  L.V = V;
  L.M = ExMatrix(n, n);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)
      L.M(j, k) = T.diff(as_symbol(qd[j])).diff(as_symbol(qd[k])).expand();
  L.b = euler_lagrange_bias(T, V, q, qd);
  L.x = {jx, jy, theta};
  L.J = ExMatrix(3, n);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < n; ++k) L.J(r, k) = L.x[r].diff(as_symbol(q[k]));
  L.Jdot_qd.resize(3);
  for (int r = 0; r < 3; ++r) {
    ex a = 0;
    for (int k = 0; k < n; ++k) a += velocity(L.J(r, k)) * qd[k];
    L.Jdot_qd[r] = a;
  }
  return L;
}

ex trig_normal_form(const ex& e) {
  // Collect the distinct angles, name their sines and cosines.
  GiNaC::exset trig;
  e.find(GiNaC::sin(GiNaC::wild()), trig);
  e.find(GiNaC::cos(GiNaC::wild()), trig);
  std::map<ex, std::pair<symbol, symbol>, GiNaC::ex_is_less> angle;
  GiNaC::exmap to_symbols;
  for (const auto& t : trig) {
    const ex arg = t.op(0);
    auto it = angle.find(arg);
    if (it == angle.end()) it = angle.emplace(arg, std::make_pair(symbol("S"), symbol("C"))).first;
    to_symbols[GiNaC::sin(arg)] = it->second.first;
    to_symbols[GiNaC::cos(arg)] = it->second.second;
  }
  ex r = e.subs(to_symbols).expand();
  // S² -> 1 - C² for each angle: {S² + C² - 1} is a Gröbner basis (pairwise coprime leading
  // terms), so the remainder, linear in every S, is a normal form.
  for (const auto& [arg, sc] : angle) {
    const symbol& S = sc.first;
    const symbol& C = sc.second;
    r = r.expand();
    const int deg = r.degree(S);
    ex out = 0;
    for (int d = 0; d <= deg; ++d) {
      const ex coeff = r.coeff(S, d);
      // S^d = S^(d mod 2) (1 - C²)^(d / 2)
      out += coeff * GiNaC::pow(S, d % 2) * GiNaC::pow(1 - C * C, d / 2);
    }
    r = out;
  }
  return r.expand();
}

}  // namespace underact::gen
