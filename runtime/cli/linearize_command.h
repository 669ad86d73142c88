// `underact linearize SPEC --q ... --qd ... [--tau ...] [--braked JOINTS] [--dt S]
// [--backend numeric|generated]` (docs/cli.md): the arm's linearisation x' = A x + B tau_a about
// one state (runtime/model/linearization.h), the actuated joints' columns only, with the rank and
// smallest singular value of its controllability matrix; with --braked also the system with those
// passive joints locked; with --dt the zero-order-hold discrete pairs instead. JSON on stdout.
#pragma once

#include <ostream>
#include <string>

namespace underact::cli {

struct LinearizeOptions {
  std::string spec_path;
  std::string q, qd;    ///< n values each (rad, rad/s; a prismatic joint's m, m/s)
  std::string tau;      ///< r values (the actuated joints, spec order); empty: zeros
  std::string braked;   ///< passive joints to lock: names or 1-based numbers, comma-separated
  double dt = 0;        ///< > 0: discrete time with this period (s)
  std::string backend;  ///< "numeric", "generated", or empty: generated where compiled in
};

/// Runs the command; throws description::SpecError or UsageError on bad input.
void run_linearize(const LinearizeOptions& options, std::ostream& out);

}  // namespace underact::cli
