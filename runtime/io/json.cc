#include "runtime/io/json.h"

#include <cmath>

namespace underact::io {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

Json matrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(vector(m.row(i).transpose()));
  return a;
}

std::string dump(const Json& j, int indent) {
  // Invalid UTF-8 in a name (a scenario's `name:` is the user's text) is replaced, not thrown.
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace underact::io
