#include "runtime/report/json.h"

#include <fmt/format.h>

#include <cmath>

namespace underact::json {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.17g}", v);
}

std::string vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + number(v[i]);
  return s + "]";
}

std::string matrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) s += (i ? "," : "") + vector(m.row(i).transpose());
  return s + "]";
}

std::string string(std::string_view in) {
  std::string s = "\"";
  for (char c : in) {
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\t': s += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          s += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          s += c;
    }
  }
  return s + "\"";
}

}  // namespace underact::json
