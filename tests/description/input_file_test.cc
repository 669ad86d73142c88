// Input files are regular files of at most kMaxInputFileBytes: a folder, a FIFO, a device, a file
// too large or empty each get their own message at once (a FIFO used to hang the reader, and
// /dev/zero to grow it without bound).
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "description/robot_spec.h"
#include "description/yaml_node.h"
#include "tests/support/run_command.h"

using underact::description::kMaxInputFileBytes;
using underact::description::load_robot_spec;
using underact::description::read_text_file;
using underact::description::SpecError;

namespace {

std::string error_of_file(const std::string& path) {
  try {
    load_robot_spec(path);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a folder, a FIFO and a device are refused without reading them", "[spec][input]") {
  const std::string dir = underact::testing::temp_dir();
  CHECK(error_of_file(dir) == dir + ": error: is a folder, not a file");
  const std::string fifo = dir + "/robot.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(error_of_file(fifo) == fifo + ": error: is not a regular file (it is a FIFO)");
  CHECK(error_of_file("/dev/zero") ==
        "/dev/zero: error: is not a regular file (it is a character device)");
  CHECK(error_of_file(dir + "/none.yaml") == dir + "/none.yaml: error: cannot open file");
}

TEST_CASE("an input file is at most 1 MiB, an empty one has its own message", "[spec][input]") {
  const std::string dir = underact::testing::temp_dir();
  const std::string big = dir + "/big.yaml";
  {
    std::ofstream f(big, std::ios::binary);
    f << "name: two\n" << std::string(kMaxInputFileBytes, '#');
  }
  CHECK(error_of_file(big) ==
        big + ": error: larger than the limit of 1048576 bytes on an input file");
  const std::string fits = dir + "/fits.yaml";
  underact::testing::write_file(fits, std::string(kMaxInputFileBytes, ' '));
  CHECK(read_text_file(fits).size() == kMaxInputFileBytes);
  CHECK(error_of_file(fits) == fits + ":1:1: error: the file is empty (expected a YAML map)");
  const std::string empty = dir + "/empty.yaml";
  underact::testing::write_file(empty, "");
  CHECK(error_of_file(empty) == empty + ":1:1: error: the file is empty (expected a YAML map)");
}
