#include "runtime/io/write_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace underact::io {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  write_all_atomically({{path, write}});
}

void write_all_atomically(const std::vector<OutputFile>& files) {
  std::vector<fs::path> temps, renamed;
  const auto undo = [&] {
    std::error_code ignore;
    for (const fs::path& p : temps) fs::remove(p, ignore);
    for (const fs::path& p : renamed) fs::remove(p, ignore);
  };
  for (const OutputFile& file : files) {
    const fs::path tmp = file.path.string() + ".tmp";
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) {
      const std::string why = std::strerror(errno);
      undo();
      throw std::runtime_error(fmt::format("cannot write '{}': {}", tmp.string(), why));
    }
    temps.push_back(tmp);
    try {
      file.write(f);
    } catch (...) {
      f.close();
      undo();
      throw;
    }
    f.flush();
    f.close();
    if (!f) {
      const std::string why = std::strerror(errno);
      undo();
      throw std::runtime_error(fmt::format("cannot write '{}': {}", tmp.string(), why));
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temps[i], files[i].path, ec);
    if (ec) {
      undo();
      throw std::runtime_error(
          fmt::format("cannot write '{}': {}", files[i].path.string(), ec.message()));
    }
    renamed.push_back(files[i].path);
  }
}

void replace_folder(const fs::path& dir, const std::function<void(const fs::path&)>& fill) {
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  fs::create_directories(parent);
  const std::string tag = fmt::format(".{}.tmp-{}", dir.filename().string(), ::getpid());
  const fs::path stage = parent / tag;
  std::error_code ec;
  fs::remove_all(stage, ec);
  try {
    fs::create_directories(stage);
    fill(stage);
    if (fs::exists(dir)) {
      const fs::path old = parent / (tag + "-old");
      fs::rename(dir, old);
      fs::rename(stage, dir);
      fs::remove_all(old, ec);
    } else {
      fs::rename(stage, dir);
    }
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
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
