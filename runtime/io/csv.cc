#include "runtime/io/csv.h"

#include <iterator>

namespace underact::io {

std::string csv_header(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t c = 0; c < columns.size(); ++c) line += (c ? "," : "") + columns[c];
  return line + '\n';
}

void append_csv_row(fmt::memory_buffer& out, const double* values, int count) {
  for (int c = 0; c < count; ++c) fmt::format_to(std::back_inserter(out), "{}{:.17g}", c ? "," : "", values[c]);
  out.push_back('\n');
}

}  // namespace underact::io
