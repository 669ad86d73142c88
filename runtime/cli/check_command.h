// `underact check SPEC [--samples N] [--seed S] [--json] [--scenario FILE]` (docs/coupling.md):
// for every admissible q_c the coupling index of M_pd (eqs. (17), (20)) and the driving joints'
// torque authority against gravity, and for every x_a (n <= 3) the index of M_p K_p (eq. (12)),
// over seeded samples of the joint ranges; a table (or JSON) and the recommended choice. With
// --scenario, that joint-space scenario simulated under every q_c (numeric backend), the
// converging choices ranked first.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "runtime/coupling/configuration_sampler.h"
#include "runtime/io/json.h"
#include "runtime/model/coupling.h"
#include "runtime/sim/run_summary.h"
#include "runtime/sim/scenario.h"

namespace underact::cli {

struct CheckOptions {
  std::string spec_path;
  int samples = coupling::kDefaultSamples;
  std::uint64_t seed = coupling::kDefaultSeed;
  bool json = false;
  std::string scenario_path;  ///< --scenario: empty for none
};

/// One scenario run of `check --scenario`: the scenario under one q_c.
struct CandidateRun {
  int choice = 0;   ///< index into CouplingReport::joint
  bool ok = false;  ///< false: the run threw, `error` says why
  std::string error;
  sim::RunSummary summary;
};

/// The scenario of --scenario, for `spec`: loaded and checked (a joint-space controller; its
/// robot the same arm as `spec`: joints, actuation, torque limits and dynamics). Throws
/// description::SpecError at the scenario's key otherwise.
sim::Scenario load_check_scenario(const std::string& path, const description::RobotSpec& spec);

/// `scenario` under every joint choice of `report` (its q_c replaced; numeric backend), in
/// parallel on TBB's threads: ranked, the converged runs first, then in report.joint_rank's
/// order. A run that throws is returned with its message.
std::vector<CandidateRun> run_candidates(const sim::Scenario& scenario,
                                         const model::CouplingReport& report);

/// The JSON of `--json`: {"choices": [{"controlled": [names], "driving": [names], "min", "p5",
/// "median", "near_singular", "weak", "authority_min", "authority_p5", "authority_median",
/// "authority_short", "authority_enough"}, ...] best first, "recommended": [names], "samples",
/// "seed", "cartesian": the same for x_a without the authority (null where the arm has no
/// Cartesian law), and "scenario": null, or {"file", "runs": [{"controlled", "driving", "ok",
/// "error", "converged", "brake_times_s", "final_error_deg", "diagnosis"}, ...] ranked,
/// "recommended": the first converged run's q_c or null}}.
io::Json check_json(const description::RobotSpec& spec, const model::CouplingReport& report,
                    const CheckOptions& options, const std::vector<CandidateRun>& runs = {});

/// Runs the command and prints the table (or the JSON) to `out`; throws description::SpecError
/// on a bad spec or scenario and UsageError on a bad --samples.
void run_check(const CheckOptions& options, std::ostream& out);

}  // namespace underact::cli
