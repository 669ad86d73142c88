#include "generator/ir.h"

namespace underact::gen {

ex Builder::let(const std::string& hint, const ex& value) {
  if (GiNaC::is_a<GiNaC::numeric>(value) || GiNaC::is_a<GiNaC::symbol>(value)) return value;
  Statement s;
  s.kind = Statement::Kind::assign;
  s.target = symbol(hint + "_" + std::to_string(counter_++));
  s.value = value;
  body_.push_back(s);
  return s.target;
}

void Builder::guard(const ex& value, const ex& bound) {
  Statement s;
  s.kind = Statement::Kind::guard;
  s.value = value;
  s.bound = bound;
  body_.push_back(s);
}

std::pair<GiNaC::numeric, ex> split_coefficient(const ex& term) {
  using GiNaC::numeric;
  if (GiNaC::is_a<numeric>(term)) return {GiNaC::ex_to<numeric>(term), ex(1)};
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    numeric c = 1;
    ex rest = 1;
    for (std::size_t i = 0; i < term.nops(); ++i) {
      if (GiNaC::is_a<numeric>(term.op(i)))
        c *= GiNaC::ex_to<numeric>(term.op(i));
      else
        rest *= term.op(i);
    }
    return {c, rest};
  }
  return {numeric(1), term};
}

void collect_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
  if (GiNaC::is_a<symbol>(e)) {
    out.insert(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

ex substitute_temporaries(const std::vector<Statement>& body, const ex& e) {
  GiNaC::exmap values;
  for (const auto& s : body)
    if (s.kind == Statement::Kind::assign)
      values[s.target] = s.value.subs(values, GiNaC::subs_options::no_pattern);
  return e.subs(values, GiNaC::subs_options::no_pattern);
}

}  // namespace underact::gen
