// `underact excite --robot SPEC --out EXCITE.yaml [--duration S] [--harmonics K]
// [--base-frequency HZ] [--seed N] [--restarts N] [--iterations N] [--max-speed RAD_S]
// [--max-passive-speed RAD_S] [--max-torque NM] [--range-deg DEG] [--initial-deg a,b,...]
// [--kp KP] [--kd KD]`
// (docs/identification.md, "Exciting runs"): an exciting run for identification, each actuated
// joint on a finite Fourier series optimised for the condition number of the base regressor
// within the limits (runtime/ident/excitation.h), written as a scenario `underact simulate`
// and `underact uarm` run (controller: trajectory, docs/scenario.md). The options' checks and
// the scenario are runtime/ident/excite_request.h's, which Python's underact.excite shares.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "runtime/ident/excite_request.h"

namespace underact::cli {

struct ExciteOptions {
  std::string robot;             ///< the robot spec (YAML, URDF or overlay)
  std::string out;               ///< the scenario to write
  ident::ExciteRequest request;  ///< the run's options (the flags), checked by ident::excite
};

/// Runs the command; throws description::SpecError or UsageError on bad input (nothing is
/// written then).
void run_excite(const ExciteOptions& options, std::ostream& out);

}  // namespace underact::cli
