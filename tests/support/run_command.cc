#include "tests/support/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace underact::testing {

namespace {

/// The folders temp_dir() made, removed when the test program exits (kept if
/// UNDERACT_KEEP_TEST_DIRS is set, to look at a failure's files).
struct TempDirs {
  std::vector<std::string> paths;
  ~TempDirs() {
    if (std::getenv("UNDERACT_KEEP_TEST_DIRS")) return;
    std::error_code ignore;
    for (const std::string& p : paths) std::filesystem::remove_all(p, ignore);
  }
};

TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}

}  // namespace

std::string temp_dir() {
  char path[] = "/tmp/underact_test_XXXXXX";
  if (!mkdtemp(path)) throw std::runtime_error("mkdtemp failed");
  temp_dirs().paths.push_back(path);
  return path;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_command(const std::string& command) {
  const std::string dir = temp_dir();
  const std::string out = dir + "/out", err = dir + "/err";
  const int status = std::system((command + " >" + out + " 2>" + err + " </dev/null").c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  rmdir(dir.c_str());
  return r;
}

}  // namespace underact::testing
