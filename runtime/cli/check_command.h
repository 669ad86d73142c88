// `underact check SPEC [--samples N] [--seed S] [--json]` (docs/coupling.md): for every
// admissible q_c the coupling index of M_pd (eqs. (17), (20)), and for every x_a (n <= 3) that
// of M_p K_p (eq. (12)), over seeded samples of the joint ranges; a table (or JSON) and the
// recommended choice.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "runtime/coupling/configuration_sampler.h"
#include "runtime/io/json.h"
#include "runtime/model/coupling.h"

namespace underact::cli {

struct CheckOptions {
  std::string spec_path;
  int samples = coupling::kDefaultSamples;
  std::uint64_t seed = coupling::kDefaultSeed;
  bool json = false;
};

/// The JSON of `--json`: {"choices": [{"controlled": [names], "driving": [names], "min", "p5",
/// "median", "near_singular", "weak"}, ...] best first, "recommended": [names], "samples",
/// "seed", and "cartesian": the same for x_a (null where the arm has no Cartesian law)}.
io::Json check_json(const description::RobotSpec& spec, const CouplingReport& report,
                    const CheckOptions& options);

/// Runs the command and prints the table (or the JSON) to `out`; throws description::SpecError
/// on a bad spec and UsageError on a bad --samples.
void run_check(const CheckOptions& options, std::ostream& out);

}  // namespace underact::cli
