#include "runtime/cli/out_dir.h"

#include <fmt/format.h>

#include "runtime/cli/cli_error.h"
#include "runtime/io/write_file.h"

namespace underact::cli {

namespace fs = std::filesystem;

fs::path check_out_dir(const std::string& out, std::string_view what) {
  if (const std::string why = io::out_dir_problem(out); !why.empty())
    throw UsageError(fmt::format("{}: {}", what, why));
  const fs::path dir = fs::absolute(out).lexically_normal();
  return dir.has_filename() ? dir : dir.parent_path();
}

}  // namespace underact::cli
