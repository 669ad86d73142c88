// Small JSON text helpers for reports: numbers with 17 significant digits (round-trip exact),
// non-finite values as null.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace underact::json {

std::string number(double v);
std::string vector(const Eigen::Ref<const Eigen::VectorXd>& v);
std::string matrix(const Eigen::Ref<const Eigen::MatrixXd>& m);  ///< rows of columns
std::string string(std::string_view s);                           ///< quoted and escaped

}  // namespace underact::json
