#include "runtime/io/write_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace underact::io {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    write(f);
    f.flush();
    if (!f) {
      f.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
  }
}

std::string out_dir_problem(const fs::path& out) {
  if (out.empty()) return "empty path";
  const fs::path dir = fs::absolute(out).lexically_normal();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return fmt::format("'{}' exists and is not a folder", out.string());
  fs::path p = dir.has_filename() ? dir.parent_path() : dir.parent_path().parent_path();
  while (!fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    return fmt::format("'{}' cannot be created: '{}' is not a folder", out.string(), p.string());
  const fs::path writable = fs::exists(dir, ec) ? dir : p;
  if (::access(writable.c_str(), W_OK) != 0)
    return fmt::format("'{}' cannot be {}: '{}' is not writable", out.string(),
                       writable == dir ? "written" : "created", writable.string());
  return {};
}

std::string create_out_dir(const fs::path& out) {
  const fs::path dir = fs::absolute(out).lexically_normal();
  std::error_code ec;
  std::vector<fs::path> missing;  // innermost first
  for (fs::path p = dir.has_filename() ? dir : dir.parent_path(); !fs::exists(p, ec);
       p = p.parent_path())
    missing.push_back(p);
  fs::create_directories(dir, ec);
  if (!ec && fs::is_directory(dir)) return {};
  const std::string why = ec ? ec.message() : "not a folder";
  std::error_code ignore;
  for (const fs::path& p : missing) fs::remove(p, ignore);  // only empty folders go
  return fmt::format("'{}' cannot be created: {}", out.string(), why);
}

}  // namespace underact::io
