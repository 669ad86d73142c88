// Functions the kernels need beyond GiNaC's own: fmax2(a, b) = max(a, b), emitted as fmax, and
// ifgt(a, b, x, y) = (a > b ? x : y), emitted as C's conditional (the pivot choice of a
// factorisation). (|x| is GiNaC's abs, emitted as fabs.)
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace underact::gen {

DECLARE_FUNCTION_2P(fmax2)
DECLARE_FUNCTION_4P(ifgt)

/// max_i |e_i| as a chain of fmax2 and abs (0 for an empty list).
GiNaC::ex max_abs(const std::vector<GiNaC::ex>& e);

}  // namespace underact::gen
