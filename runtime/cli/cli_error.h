// Errors of the command line: bad flags and bad values are exit code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/model/arm_model.h"

namespace underact::cli {

/// 3: `--require-convergence` and the run did not converge (summary.json is written all the same).
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2, kExitNotConverged = 3 };

/// A bad command-line value; the message names the flag.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `--backend`: "numeric", "generated", or empty (the best available); UsageError otherwise.
model::Backend parse_backend(const std::string& text);

/// Parses `a,b,c` given to `flag` into exactly `count` finite numbers (count < 0: any number).
std::vector<double> parse_number_list(const std::string& flag, const std::string& text, int count);

}  // namespace underact::cli
