// Forward-mode differentiation of the kernel IR: the derivative of a straight-line program is a
// straight-line program (docs/generator.md, "Derivative kernels").
//
// For the statements of a Builder from some index on and chosen input symbols x_1..x_m, each
// temporary t = f(u_1, ..., u_k) gets the tangents dt/dx_j = sum_u (df/du) du/dx_j, built with
// GiNaC::diff of the statement's value with respect to each symbol it reads, chained through the
// tangents of the temporaries before it. Exact zeros are skipped (a temporary that does not
// depend on x_j has no tangent for it, and costs nothing), so the derivative program keeps the
// recursive algorithm's structure and sharing: its cost is a small multiple of the program's per
// direction, never the closed form's swell. Temporaries bound before the first differentiated
// statement, and every other symbol, are constants.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "generator/ir.h"

namespace underact::gen {

/// The tangents of a differentiated program: per symbol (an input of `wrt` or a temporary) its
/// derivatives in every direction, an exact 0 where it does not depend on that input.
class Tangents {
 public:
  explicit Tangents(std::vector<ex> wrt);
  const std::vector<ex>& wrt() const { return wrt_; }
  /// d e / d wrt[j] of an expression over the program's temporaries and inputs, in terms of
  /// them and of the tangent temporaries (not bound; the caller lets or outputs it).
  ex of(const ex& e, std::size_t j) const;
  /// The tangents of symbol s (null where s depends on no input of wrt).
  const std::vector<ex>* find(const ex& s) const;

 private:
  friend Tangents differentiate(Builder& B, std::size_t first, const std::vector<ex>& wrt);
  std::vector<ex> wrt_;
  std::map<ex, std::vector<ex>, GiNaC::ex_is_less> d_;
};

/// Appends to B the tangent statements of B's statements [first, end) with respect to the
/// symbols `wrt` (each a symbol read by the program, e.g. q[i] or qd[i]), and returns the
/// tangents. Guards are not differentiated (a guard has no value).
Tangents differentiate(Builder& B, std::size_t first, const std::vector<ex>& wrt);

/// The n x m Jacobian d outputs / d wrt of `outputs` (expressions over the program), each
/// non-trivial entry bound to a temporary of B: entry (i, j) = d outputs[i] / d wrt[j].
ExMatrix jacobian_of(Builder& B, const Tangents& t, const std::vector<ex>& outputs,
                     const std::string& hint);

}  // namespace underact::gen
