#include "runtime/cli/out_dir.h"

#include <fmt/format.h>
#include <unistd.h>

#include "runtime/cli/cli_error.h"

namespace underact::cli {

namespace fs = std::filesystem;

fs::path check_out_dir(const std::string& out, std::string_view what) {
  if (out.empty()) throw UsageError(fmt::format("{}: empty path", what));
  const fs::path dir = fs::absolute(out).lexically_normal();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError(fmt::format("{}: '{}' exists and is not a folder", what, out));
  fs::path p = dir.has_filename() ? dir.parent_path() : dir.parent_path().parent_path();
  while (!fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    throw UsageError(
        fmt::format("{}: '{}' cannot be created: '{}' is not a folder", what, out, p.string()));
  const fs::path writable = fs::exists(dir, ec) ? dir : p;
  if (::access(writable.c_str(), W_OK) != 0)
    throw UsageError(fmt::format("{}: '{}' cannot be {}: '{}' is not writable", what, out,
                                 writable == dir ? "written" : "created", writable.string()));
  return dir.has_filename() ? dir : dir.parent_path();
}

}  // namespace underact::cli
