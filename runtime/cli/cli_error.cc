#include "runtime/cli/cli_error.h"

#include <fmt/format.h>

#include <cmath>

#include "description/yaml_node.h"

namespace underact::cli {

model::Backend parse_backend(const std::string& text) {
  if (text.empty()) return model::Backend::best;
  if (text == "numeric") return model::Backend::numeric;
  if (text == "generated") return model::Backend::generated;
  throw UsageError(fmt::format("--backend: '{}' is not a backend (numeric or generated)", text));
}

std::vector<double> parse_number_list(const std::string& flag, const std::string& text, int count) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(',', start);
    std::string item =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    const std::optional<double> v = description::parse_number(item);
    if (!v || !std::isfinite(*v))
      throw UsageError(fmt::format("{}: '{}' is not a finite number (in '{}')", flag, item, text));
    values.push_back(*v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (count >= 0 && static_cast<int>(values.size()) != count)
    throw UsageError(fmt::format("{}: expected {} comma-separated values, got {} ('{}')", flag,
                                 count, values.size(), text));
  return values;
}

}  // namespace underact::cli
