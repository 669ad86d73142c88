// Running the command-line programs from tests: exit code, stdout and stderr.
#pragma once

#include <string>

namespace underact::testing {

#ifdef UNDERACT_BINARY_DIR
/// The programs under test, in the build tree (every test target defines UNDERACT_BINARY_DIR).
inline const std::string kUnderactProgram = UNDERACT_BINARY_DIR "/runtime/underact";
inline const std::string kGeneratorProgram = UNDERACT_BINARY_DIR "/generator/underact-gen";
/// The short names the test files use (a using-declaration in each).
inline const std::string& kUnderact = kUnderactProgram;
#endif
#ifdef UNDERACT_SOURCE_DIR
/// The shipped scenarios, with the trailing slash: kScenarios + "J1.yaml".
inline const std::string kScenarios = UNDERACT_SOURCE_DIR "/scenarios/";
#endif

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `command` through /bin/sh and captures its output.
CommandResult run_command(const std::string& command);

/// A new empty temporary folder under /tmp, removed with its contents when the test program
/// exits (unless UNDERACT_KEEP_TEST_DIRS is set).
std::string temp_dir();
void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);

}  // namespace underact::testing
