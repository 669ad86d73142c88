// JSON output, written with nlohmann-json: objects keep the order their keys were added in, every
// number is printed in the shortest form that reads back to the same double (round-trip exact,
// at most 17 significant digits), and non-finite values (NaN: "none", ±inf) are null.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace underact::io {

/// A JSON value whose objects keep their insertion order (summary.json's keys as documented).
using Json = nlohmann::ordered_json;

/// A number; NaN and ±inf become null.
Json number(double v);
/// An array of numbers.
Json vector(const Eigen::Ref<const Eigen::VectorXd>& v);
/// An array of rows, each an array of numbers.
Json matrix(const Eigen::Ref<const Eigen::MatrixXd>& m);
/// The text of `j`: `indent` < 0 on one line, else pretty-printed with that many spaces.
std::string dump(const Json& j, int indent = 2);

}  // namespace underact::io
