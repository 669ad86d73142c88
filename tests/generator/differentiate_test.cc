// Forward-mode differentiation of the kernel IR: on small programs the derivative program equals
// GiNaC's diff of the substituted plain expression; exact zeros get no statement; temporaries
// bound before the differentiated statements are constants; and a robot's inverse-dynamics
// derivative kernel equals the derivative of its plain torques.
#include "generator/differentiate.h"

#include <catch2/catch.hpp>

#include "bench/chain_spec.h"
#include "description/robot_spec.h"
#include "generator/kernels.h"
#include "generator/symbols.h"

using namespace underact::gen;

namespace {
const symbol dx("x"), dy("y"), dz("z");

// d e / d s of the program's plain expression, minus the derivative program's value: zero
// where they agree (both substituted down to the inputs).
ex derivative_gap(const Builder& B, const Tangents& t, const ex& e, std::size_t j) {
  const ex plain = substitute_temporaries(B.statements(), e);
  const ex want = plain.diff(GiNaC::ex_to<symbol>(t.wrt()[j]));
  const ex got = substitute_temporaries(B.statements(), t.of(e, j));
  return (want - got).expand().normal();
}

int assigns(const Builder& B) {
  int n = 0;
  for (const auto& s : B.statements()) n += s.kind == Statement::Kind::assign;
  return n;
}
}  // namespace

TEST_CASE("the derivative program is the derivative of the plain expression",
          "[generator][differentiate]") {
  Builder B;
  const ex a = B.let("a", GiNaC::sin(dx) * dy + dz);
  const ex b = B.let("b", a * a + GiNaC::cos(a * dx));
  const ex c = B.let("c", b / (1 + dy * dy) - 3 * a);
  const Tangents t = differentiate(B, 0, {dx, dy});
  for (const ex& e : {a, b, c, c * b + dx})
    for (std::size_t j = 0; j < 2; ++j) {
      INFO(e << " in " << t.wrt()[j]);
      CHECK(derivative_gap(B, t, e, j).is_zero());
    }
}

TEST_CASE("exact zeros get no tangent statement", "[generator][differentiate]") {
  Builder B;
  const ex a = B.let("a", GiNaC::sin(dx) * dz);  // depends on x only (z is a constant)
  const ex b = B.let("b", dz * dz + 1);          // on neither
  const ex c = B.let("c", a + dy);               // on both
  const int before = assigns(B);
  const Tangents t = differentiate(B, 0, {dx, dy});
  CHECK(t.find(b) == nullptr);
  REQUIRE(t.find(a) != nullptr);
  CHECK((*t.find(a))[1].is_zero());  // d a / d y
  REQUIRE(t.find(c) != nullptr);
  CHECK((*t.find(c))[1] == 1);  // d c / d y: no statement for a constant 1 (Builder::let)
  // a: one statement, its partial cos(x) z, which is also its tangent in x (times 1: no new
  // statement); c: its partials in a and y are 1, so its tangents are that temporary and the
  // number 1, bound to nothing new. b: nothing.
  CHECK(assigns(B) - before == 1);
  CHECK(t.of(b, 0).is_zero());
}

TEST_CASE("temporaries bound before the first differentiated statement are constants",
          "[generator][differentiate]") {
  Builder B;
  const ex held = B.let("held", dx * dx);  // say, an acceleration already solved for
  const std::size_t first = B.statements().size();
  const ex e = B.let("e", held * dx + dy);
  const Tangents t = differentiate(B, first, {dx});
  // d e / dx with held fixed: held, not held + 2 x^2.
  CHECK((substitute_temporaries(B.statements(), t.of(e, 0)) - dx * dx).expand().is_zero());
}

TEST_CASE("a robot's inverse-dynamics derivatives are the derivatives of its torques",
          "[generator][differentiate]") {
  // tau = M(q) qdd + b(q, qd) of a three-link arm from the dynamics kernel's plain M and b,
  // differentiated by GiNaC, against the derivative kernel substituted down to the inputs, both
  // evaluated with every symbol (q, qd, qdd, the parameters) at a value of its own.
  const auto spec = underact::bench::alternating_chain(3);
  const ModelSymbols sym = make_symbols(spec, false);
  const std::vector<Kernel> ks = derive_kernels(spec, sym, ForwardDynamics::ldlt, true);
  const Kernel* dyn = nullptr;
  const Kernel* der = nullptr;
  for (const Kernel& k : ks) {
    if (k.name == "dynamics") dyn = &k;
    if (k.name == "inverse_dynamics_derivatives") der = &k;
  }
  REQUIRE(dyn);
  REQUIRE(der);
  GiNaC::exmap at;
  int next = 0;
  for (const auto& [leaf, c_text] : sym.c_names) at[leaf] = GiNaC::numeric(3 + next++ % 7, 10);
  const int n = sym.n;
  for (int i = 0; i < n; ++i) {
    ex tau = substitute_temporaries(dyn->body, dyn->outputs[1].elements[i]);
    for (int k = 0; k < n; ++k)
      tau += substitute_temporaries(dyn->body, dyn->outputs[0].elements[i * n + k]) * sym.qdd[k];
    for (int j = 0; j < n; ++j)
      for (int w = 0; w < 2; ++w) {
        const ex x = (w == 0 ? sym.q : sym.qd)[j];
        const ex want = tau.diff(GiNaC::ex_to<symbol>(x)).subs(at).evalf();
        const ex got =
            substitute_temporaries(der->body, der->outputs[w].elements[i * n + j]).subs(at).evalf();
        INFO("d tau_" << i << " / d " << x << ": " << want << " and " << got);
        REQUIRE(GiNaC::is_a<GiNaC::numeric>(want - got));
        CHECK(GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(want - got)) <
              1e-12 * (1 + GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(want))));
      }
  }
}
