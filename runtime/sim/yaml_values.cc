#include "runtime/sim/yaml_values.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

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

Eigen::MatrixXd read_gain(const Node& n, int r, NumberCheck check) {
  if (n.is_scalar()) return check(n) * Eigen::MatrixXd::Identity(r, r);
  n.expect_sequence(r);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(r, r);
  if (r > 0 && n.at(0).is_sequence()) {
    for (int i = 0; i < r; ++i) m.row(i) = read_vector(n.at(i), r, 1.0, check).transpose();
  } else {
    for (int i = 0; i < r; ++i) m(i, i) = check(n.at(i));
  }
  return m;
}

std::string resolve_path(const Node& n) {
  namespace fs = std::filesystem;
  const fs::path p(n.as_string());
  if (p.is_absolute()) return p.string();
  return (fs::path(n.file()).parent_path() / p).lexically_normal().string();
}

std::string read_named_file(const Node& n, const char* what, std::string& path) {
  const std::string rel = n.as_string();
  if (rel.empty()) n.fail(fmt::format("must name a {} file", what));
  path = resolve_path(n);
  try {
    return spec::read_text_file(path);
  } catch (const spec::SpecError&) {
    n.fail(fmt::format("cannot read the {} '{}' ({})", what, rel, path));
  }
}

}  // namespace underact::sim
