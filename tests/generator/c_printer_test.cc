// The C printer: golden text for tiny expressions.
#include "generator/c_printer.h"

#include <catch2/catch.hpp>

#include "generator/functions.h"

using namespace underact::gen;
using GiNaC::numeric;

namespace {
const symbol a("a"), b("b"), c("c"), q0("q0");
std::string print(const ex& e) { return CPrinter({{q0, "q[0]"}}).print(e); }
}  // namespace

TEST_CASE("sums, products, quotients and powers print as C", "[generator][printer]") {
  CHECK(print(a + b) == "a + b");
  CHECK(print(b - 2 * a) == "-2.0 * a + b");
  CHECK(print(-a * b) == "-a * b");
  CHECK(print(a / b) == "a / b");
  CHECK(print(1 / (a * b)) == "1.0 / (a * b)");
  CHECK(print(3 / a) == "3.0 / a");
  CHECK(print(GiNaC::pow(a, 3)) == "a * a * a");
  CHECK(print(GiNaC::pow(a, -2)) == "1.0 / (a * a)");
  CHECK(print(GiNaC::pow(a + b, 2)) == "(a + b) * (a + b)");
  CHECK(print((a + b) * c) == "(a + b) * c");
  CHECK(print(a * b / (c * c)) == "a * b / (c * c)");
  CHECK(print(a - 1) == "a - 1.0");
  CHECK(print(q0 * a) == "a * q[0]");
}

TEST_CASE("functions print as their C names", "[generator][printer]") {
  CHECK(print(GiNaC::sin(q0) * GiNaC::cos(a)) == "cos(a) * sin(q[0])");
  CHECK(print(GiNaC::abs(a)) == "fabs(a)");
  CHECK(print(fmax2(GiNaC::abs(a), GiNaC::abs(b))) == "fmax(fabs(a), fabs(b))");
}

TEST_CASE("numbers print with 17 significant digits, always as doubles", "[generator][printer]") {
  CHECK(CPrinter::number(numeric(2)) == "2.0");
  CHECK(CPrinter::number(numeric(1, 3)) == "0.33333333333333331");
  CHECK(CPrinter::number(numeric(1, 10)) == "0.10000000000000001");
  CHECK(CPrinter::number(numeric(-5, 2)) == "-2.5");
  CHECK(print(ex(numeric(-1, 2))) == "-0.5");
  CHECK(print(a * numeric(-1, 2)) == "-0.5 * a");
}

TEST_CASE("what C cannot express is an explicit error", "[generator][printer]") {
  CHECK_THROWS_WITH(print(GiNaC::sqrt(a)), Catch::Contains("non-integer power"));
  CHECK_THROWS_WITH(print(GiNaC::exp(a)), Catch::Contains("cannot emit the function exp"));
  CHECK_THROWS_WITH(print(GiNaC::lst{a, b}), Catch::Contains("cannot emit the expression"));
  CHECK_THROWS_WITH(CPrinter::number(numeric(1) + numeric(2) * GiNaC::I),
                    Catch::Contains("complex"));
}
