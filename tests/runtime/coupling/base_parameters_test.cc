// base_parameters.h on matrices whose dependencies are known: kept columns in priority order,
// beta, the base parameter values, the text, and the regressor's names and priority.
#include "runtime/coupling/base_parameters.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

using namespace underact::coupling;

TEST_CASE("base_parameters keeps independent columns in priority order and regroups the rest",
          "[base]") {
  Eigen::MatrixXd W = Eigen::MatrixXd::Random(40, 6);
  W.col(3) = 2.0 * W.col(0) - 0.5 * W.col(1);  // dependent on columns 0 and 1
  W.col(5).setZero();                          // vanishes
  BaseParameters b = base_parameters(W, {0, 1, 2, 3, 4, 5});
  CHECK(b.columns == 6);
  CHECK(b.base == std::vector<int>{0, 1, 2, 4});
  CHECK(b.dependent == std::vector<int>{3, 5});
  CHECK(b.beta(0, 0) == Approx(2.0));
  CHECK(b.beta(1, 0) == Approx(-0.5));
  CHECK(b.beta(2, 0) == 0.0);  // below 1e-9 of beta's largest: an exact zero
  CHECK(b.beta(3, 0) == 0.0);
  CHECK(b.beta.col(1).isZero(0.0));
  Eigen::VectorXd pi(6);
  pi << 1, 2, 3, 3, 5, 6;
  const Eigen::VectorXd pb = b.of(pi);
  CHECK(pb[0] == Approx(1 + 2.0 * 3));
  CHECK(pb[1] == Approx(2 - 0.5 * 3));
  CHECK((b.base_columns(W) * pb - W * pi).norm() <= 1e-12 * (W * pi).norm());
  const std::string text = format_base_parameters(b, {"a", "b", "c", "d", "e", "f"});
  CHECK(text == "  a + 2 d\n  b - 0.5 d\n  c\n  e\n  not in tau: f\n");

  // Column 3 first: it is kept and column 1, now its combination with 0, regrouped.
  b = base_parameters(W, {3, 0, 1, 2, 4, 5});
  CHECK(b.base == std::vector<int>{0, 2, 3, 4});
  CHECK(b.dependent == std::vector<int>{1, 5});
  CHECK_THROWS_AS(base_parameters(W, {0, 1, 2}), std::invalid_argument);
}

TEST_CASE("the regressor's names and priority: per joint, inertias before masses", "[base]") {
  CHECK(regressor_parameter_names(1, true) == std::vector<std::string>{"m1", "mx1", "my1", "mz1",
                                                                       "xx1", "xy1", "xz1", "yy1",
                                                                       "yz1", "zz1", "fv1", "fc1"});
  CHECK(regressor_priority(2, false) == std::vector<int>{3, 1, 2, 4, 5, 9, 7, 8, 10, 11, 0, 6});
  std::vector<int> spatial = regressor_priority(2, true);
  std::sort(spatial.begin(), spatial.end());
  for (int i = 0; i < 24; ++i) CHECK(spatial[static_cast<std::size_t>(i)] == i);
}
