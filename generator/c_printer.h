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
  explicit CPrinter(std::map<ex, std::string, GiNaC::ex_is_less> names = {});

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
};

}  // namespace underact::gen
