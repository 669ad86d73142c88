// Running another program (underact-gen, the C compiler) and collecting what it printed: no
// shell, so arguments need no quoting. Not for real-time code.
#pragma once

#include <string>
#include <vector>

namespace underact::io {

struct ProcessResult {
  bool started = false;  ///< false: the program was not found or could not be run
  int exit_code = -1;    ///< its exit status; 128 + N when killed by signal N
  std::string output;    ///< stdout and stderr together, at most 64 KiB
};

/// Runs argv[0] (looked up on PATH unless it contains a '/') with argv, and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv);

/// The program `name` as run_process would find it: `name` itself if it contains a '/', else
/// the first executable `DIR/name` of $PATH; empty if there is none.
std::string find_program(const std::string& name);

/// The C compiler: $CC split at spaces (e.g. "ccache gcc"), else `cc`.
std::vector<std::string> c_compiler();

/// The commands `underact-gen --shared` compiles the C files `sources` (NAME.c, NAME_table.c)
/// into the shared object `object` with, in the order tried: the C compiler (c_compiler()) with
/// -std=c99 -O3 -fPIC -shared and -lm; on x86-64 glibc first with glibc's vector sin and cos
/// (-DUNDERACT_LIBMVEC, -lmvec), as CMake builds the robots compiled in
/// (cmake/UnderactRobot.cmake), then plain C if that fails. The kernel cache keys its objects by
/// them (runtime/model/kernel_cache.h), so a change of compiler or flags rebuilds.
std::vector<std::vector<std::string>> shared_object_commands(
    const std::string& object, const std::vector<std::string>& sources);

}  // namespace underact::io
