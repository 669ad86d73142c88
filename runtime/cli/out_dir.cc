#include "runtime/cli/out_dir.h"

#include <fmt/format.h>
#include <unistd.h>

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

void check_out_file(const std::string& path, std::string_view what) {
  if (path.empty()) throw UsageError(fmt::format("{}: empty path", what));
  std::error_code ec;
  const fs::path file = fs::absolute(path).lexically_normal();
  if (!file.has_filename() || fs::is_directory(file, ec))
    throw UsageError(fmt::format("{}: '{}' is a folder, not a file", what, path));
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw UsageError(fmt::format("{}: '{}' exists and is not a regular file", what, path));
  const fs::path dir = file.parent_path();
  if (!fs::is_directory(dir, ec))
    throw UsageError(
        fmt::format("{}: '{}': its folder '{}' does not exist", what, path, dir.string()));
  if (::access(dir.c_str(), W_OK) != 0)
    throw UsageError(
        fmt::format("{}: '{}': its folder '{}' is not writable", what, path, dir.string()));
}

}  // namespace underact::cli
