// Prints GiNaC expressions as C: one method per node kind, parentheses by precedence, integer
// powers as products, x^-1 as a division, numbers as double literals with 17 significant
// digits (they round-trip exactly), and an explicit error on anything else.
#pragma once

#include <map>
#include <string>

#include "generator/ir.h"

namespace underact::gen {

class CPrinter {
 public:
  /// `names`: the C text of leaf symbols (e.g. q0 → "q[0]"); other symbols print their name.
  explicit CPrinter(std::map<ex, std::string, GiNaC::ex_is_less> names = {},
                    bool vector_loop = false);

  /// Throws std::invalid_argument for an expression C cannot express this way.
  std::string print(const ex& e) const;

  /// A double literal: 17 significant digits, always with a '.' or an exponent.
  static std::string number(const GiNaC::numeric& v);

 private:
  enum Precedence { kSum = 0, kProduct = 1, kUnary = 2, kAtom = 3 };
  std::string print(const ex& e, Precedence context) const;
  std::string print_add(const ex& e, Precedence context) const;
  std::string print_mul(const ex& e, Precedence context) const;
  std::string print_power(const ex& e, Precedence context) const;
  std::string print_function(const ex& e) const;
  std::string print_product_of(const std::vector<ex>& factors) const;

  std::map<ex, std::string, GiNaC::ex_is_less> names_;
  // For the body of a loop the compiler vectorises (the batched kernels): sin(x + 0.0), so that
  // GCC does not fuse it with cos(x) into sincos, which has no vector form (x + 0.0 differs from
  // x only at -0.0, where sin gives +0.0); max(a, b) as a > b ? a : b, a select, where fmax's NaN
  // rule would keep the loop scalar (they differ only where an operand is NaN).
  bool vector_loop_ = false;
};

}  // namespace underact::gen
