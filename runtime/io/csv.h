// CSV text of numeric tables (trajectories, the real-time log): a header line of column names,
// then one line per row, every value with 17 significant digits (round-trip exact).
#pragma once

#include <fmt/format.h>

#include <string>
#include <vector>

namespace underact::io {

/// `a,b,c\n`.
std::string csv_header(const std::vector<std::string>& columns);
/// Appends one row of `count` values and a newline to `out`; allocates only if `out` must grow.
void append_csv_row(fmt::memory_buffer& out, const double* values, int count);

}  // namespace underact::io
