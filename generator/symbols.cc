#include "generator/symbols.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace underact::gen {

ex exact_number(double v) {
  // A double is a dyadic rational: m * 2^e exactly. Keeping it rational keeps baked arithmetic
  // exact inside GiNaC; the emitter rounds once, to the nearest double, when it prints.
  if (v == 0.0) return 0;
  int e = 0;
  const double m = std::frexp(v, &e);  // v = m * 2^e, 0.5 <= |m| < 1
  const long long mant = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mant) * GiNaC::pow(GiNaC::numeric(2), e - 53);
}

ModelSymbols make_symbols(const description::RobotSpec& spec, bool bake) {
  ModelSymbols s;
  s.n = spec.dof();
  s.r = spec.actuated_count();
  s.baked = bake;
  auto leaf = [&s](const std::string& name, const std::string& c_text) {
    symbol x(name);
    s.c_names[x] = c_text;
    return ex(x);
  };
  for (int i = 0; i < s.n; ++i) s.q.push_back(leaf(fmt::format("q{}", i), fmt::format("q[{}]", i)));
  for (int i = 0; i < s.n; ++i)
    s.qd.push_back(leaf(fmt::format("qd{}", i), fmt::format("qd[{}]", i)));
  for (int i = 0; i < s.n; ++i)
    s.tau.push_back(leaf(fmt::format("tau{}", i), fmt::format("tau[{}]", i)));
  for (int i = 0; i < s.r; ++i) {
    s.qc_dd.push_back(leaf(fmt::format("qcdd{}", i), fmt::format("qc_dd[{}]", i)));
    s.qa_dd.push_back(leaf(fmt::format("qadd{}", i), fmt::format("qa_dd[{}]", i)));
    s.xa_dd.push_back(leaf(fmt::format("xadd{}", i), fmt::format("xa_dd[{}]", i)));
  }
  for (int i = 0; i < s.n; ++i) {
    const auto& l = spec.joints[i].link;
    auto param = [&](const char* field, double value) {
      return bake ? exact_number(value)
                  : leaf(fmt::format("{}{}", field, i), fmt::format("p->{}[{}]", field, i));
    };
    s.params.mass.push_back(param("mass", l.mass));
    s.params.inertia.push_back(param("inertia", l.inertia));
    s.params.length.push_back(param("length", l.length));
    s.params.com.push_back(param("com", l.com));
    s.params.axis.push_back(spec.joints[i].axis);
  }
  // Each kind of offset is a parameter where the spec has it, else an exact zero that GiNaC
  // folds away (docs/abi.md, "Parameters").
  for (std::size_t k = 0; k < description::kOffsetKinds.size(); ++k) {
    const auto& kind = description::kOffsetKinds[k];
    const bool present = (spec.*kind.present)();
    std::vector<ex>& v =
        *std::array{&s.params.zero_offset, &s.params.length_across, &s.params.com_across}[k];
    for (int i = 0; i < s.n; ++i)
      v.push_back(!present ? ex(0)
                  : bake   ? exact_number(kind.value(spec.joints[i]))
                           : leaf(fmt::format("{}{}", kind.field, i),
                                  fmt::format("p->{}[{}]", kind.field, i)));
  }
  s.params.gx = bake ? exact_number(spec.gravity[0]) : leaf("gx", "p->gravity[0]");
  s.params.gy = bake ? exact_number(spec.gravity[1]) : leaf("gy", "p->gravity[1]");
  return s;
}

}  // namespace underact::gen
