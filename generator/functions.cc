#include "generator/functions.h"

namespace underact::gen {

static GiNaC::ex fmax2_eval(const GiNaC::ex& a, const GiNaC::ex& b) {
  if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::is_a<GiNaC::numeric>(b))
    return GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b) ? b : a;
  if (a.is_equal(b)) return a;
  return fmax2(a, b).hold();
}

REGISTER_FUNCTION(fmax2, eval_func(fmax2_eval))

static GiNaC::ex ifgt_eval(const GiNaC::ex& a, const GiNaC::ex& b, const GiNaC::ex& x,
                           const GiNaC::ex& y) {
  if (x.is_equal(y)) return x;
  if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::is_a<GiNaC::numeric>(b))
    return GiNaC::ex_to<GiNaC::numeric>(a) > GiNaC::ex_to<GiNaC::numeric>(b) ? x : y;
  // 0 > |e| never holds.
  if (a.is_zero() && GiNaC::is_a<GiNaC::function>(b) &&
      GiNaC::ex_to<GiNaC::function>(b).get_name() == "abs")
    return y;
  return ifgt(a, b, x, y).hold();
}

REGISTER_FUNCTION(ifgt, eval_func(ifgt_eval))

GiNaC::ex max_abs(const std::vector<GiNaC::ex>& e) {
  GiNaC::ex m = 0;
  bool first = true;
  for (const auto& x : e) {
    if (x.is_zero()) continue;
    m = first ? GiNaC::abs(x) : fmax2(m, GiNaC::abs(x));
    first = false;
  }
  return m;
}

}  // namespace underact::gen
