#include "runtime/coupling/base_parameters.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace underact::coupling {

namespace {
constexpr const char* kPlanarNames[] = {"m", "mx", "my", "zz", "fv", "fc"};
constexpr const char* kSpatialNames[] = {"m",  "mx", "my", "mz", "xx", "xy",
                                         "xz", "yy", "yz", "zz", "fv", "fc"};
}  // namespace

std::vector<std::string> regressor_parameter_names(int n, bool spatial) {
  const int per = spatial ? 12 : 6;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < per; ++k)
      names.push_back(std::string(spatial ? kSpatialNames[k] : kPlanarNames[k]) +
                      std::to_string(i + 1));
  return names;
}

std::vector<int> regressor_priority(int n, bool spatial) {
  // Offsets within a joint's block, by group.
  const std::vector<std::vector<int>> groups =
      spatial ? std::vector<std::vector<int>>{{9, 4, 5, 6, 8, 1, 2, 10, 11}, {7, 3}, {0}}
              : std::vector<std::vector<int>>{{3, 1, 2, 4, 5}, {0}};
  const int per = spatial ? 12 : 6;
  std::vector<int> order;
  for (const auto& g : groups)
    for (int i = 0; i < n; ++i)
      for (int k : g) order.push_back(i * per + k);
  return order;
}

Eigen::VectorXd BaseParameters::of(const Eigen::VectorXd& pi) const {
  Eigen::VectorXd b(static_cast<Eigen::Index>(base.size()));
  for (std::size_t j = 0; j < base.size(); ++j) {
    double v = pi[base[j]];
    for (std::size_t k = 0; k < dependent.size(); ++k)
      v += beta(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) * pi[dependent[k]];
    b[static_cast<Eigen::Index>(j)] = v;
  }
  return b;
}

Eigen::MatrixXd BaseParameters::base_columns(const Eigen::MatrixXd& W) const {
  Eigen::MatrixXd Wb(W.rows(), static_cast<Eigen::Index>(base.size()));
  for (std::size_t j = 0; j < base.size(); ++j)
    Wb.col(static_cast<Eigen::Index>(j)) = W.col(base[j]);
  return Wb;
}

BaseParameters base_parameters(const Eigen::MatrixXd& W, const std::vector<int>& priority,
                               double tolerance) {
  const Eigen::Index cols = W.cols();
  if (static_cast<Eigen::Index>(priority.size()) != cols)
    throw std::invalid_argument("base_parameters: the priority must name every column once");
  BaseParameters b;
  b.columns = static_cast<int>(cols);
  const double largest = W.colwise().norm().maxCoeff();
  // An orthonormal basis of the kept columns' span (the scaled columns, Gram-Schmidt twice).
  Eigen::MatrixXd Q(W.rows(), std::min(W.rows(), cols));
  Eigen::Index kept = 0;
  std::vector<bool> is_base(static_cast<std::size_t>(cols), false);
  for (int c : priority) {
    const double norm = W.col(c).norm();
    if (!(norm > tolerance * largest) || kept == Q.cols()) continue;  // vanishes, or no room
    Eigen::VectorXd r = W.col(c) / norm;
    for (int pass = 0; pass < 2; ++pass) r -= Q.leftCols(kept) * (Q.leftCols(kept).transpose() * r);
    const double rest = r.norm();
    if (rest > tolerance) {
      Q.col(kept++) = r / rest;
      is_base[static_cast<std::size_t>(c)] = true;
    }
  }
  for (int c = 0; c < cols; ++c)
    (is_base[static_cast<std::size_t>(c)] ? b.base : b.dependent).push_back(c);
  const Eigen::MatrixXd Wb = b.base_columns(W);
  Eigen::MatrixXd Wd(W.rows(), static_cast<Eigen::Index>(b.dependent.size()));
  for (std::size_t k = 0; k < b.dependent.size(); ++k)
    Wd.col(static_cast<Eigen::Index>(k)) = W.col(b.dependent[k]);
  b.beta = Wb.colPivHouseholderQr().solve(Wd);
  const double scale = std::max(1.0, b.beta.size() ? b.beta.cwiseAbs().maxCoeff() : 0.0);
  b.beta = b.beta.unaryExpr([&](double v) { return std::abs(v) < 1e-9 * scale ? 0.0 : v; });
  return b;
}

std::string format_base_parameters(const BaseParameters& b, const std::vector<std::string>& names) {
  std::string s;
  char number[32];
  for (std::size_t j = 0; j < b.base.size(); ++j) {
    s += "  " + names[static_cast<std::size_t>(b.base[j])];
    for (std::size_t k = 0; k < b.dependent.size(); ++k) {
      const double v = b.beta(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k));
      if (v == 0.0) continue;
      std::snprintf(number, sizeof number, "%.6g", std::abs(v));
      s += std::string(v < 0 ? " - " : " + ") + number + " " +
           names[static_cast<std::size_t>(b.dependent[k])];
    }
    s += "\n";
  }
  std::string none;
  for (std::size_t k = 0; k < b.dependent.size(); ++k)
    if (b.beta.col(static_cast<Eigen::Index>(k)).isZero(0.0))
      none += " " + names[static_cast<std::size_t>(b.dependent[k])];
  if (!none.empty()) s += "  not in tau:" + none + "\n";
  return s;
}

}  // namespace underact::coupling
