#include "runtime/sim/yaml_values.h"

#include <fmt/format.h>

#include <cmath>

namespace underact::sim {

int integer_in(const Node& n, int lo, int hi) {
  const double v = n.as_double();
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    n.fail(fmt::format("must be an integer in {}..{}, got {}", lo, hi, n.describe()));
  return static_cast<int>(v);
}

int positive_int(const Node& n) {
  const double v = n.as_double();
  if (!(v >= 1.0) || v != std::floor(v) || v > 1e9)
    n.fail(fmt::format("must be a positive integer, got {}", n.describe()));
  return static_cast<int>(v);
}

Eigen::VectorXd read_vector(const Node& n, int size, double scale, NumberCheck check) {
  n.expect_sequence(size);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = scale * check(n.at(i));
  return v;
}

Eigen::VectorXd read_scalar_or_vector(const Node& n, int size, NumberCheck check, double scale) {
  if (n.is_scalar()) return Eigen::VectorXd::Constant(size, scale * check(n));
  return read_vector(n, size, scale, check);
}

namespace {

/// One gain entry: on the diagonal > 0 (>= 0 with `zero_ok`), off it any sign; |g| <= kMaxGain.
double gain_entry(const Node& n, bool diagonal, bool zero_ok) {
  const double v = n.as_bounded(kMaxGain);
  if (diagonal && !(v > 0.0 || (zero_ok && v == 0.0)))
    n.fail(fmt::format("must be {}, got {}", zero_ok ? "non-negative" : "positive", n.describe()));
  return v;
}

}  // namespace

Eigen::MatrixXd read_gain(const Node& n, int r, bool zero_ok) {
  if (n.is_scalar()) return gain_entry(n, true, zero_ok) * Eigen::MatrixXd::Identity(r, r);
  n.expect_sequence(r);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(r, r);
  if (r > 0 && n.at(0).is_sequence()) {
    for (int i = 0; i < r; ++i) {
      const Node row = n.at(i);
      row.expect_sequence(r);
      for (int j = 0; j < r; ++j) m(i, j) = gain_entry(row.at(j), i == j, zero_ok);
    }
  } else {
    for (int i = 0; i < r; ++i) m(i, i) = gain_entry(n.at(i), true, zero_ok);
  }
  return m;
}

}  // namespace underact::sim
