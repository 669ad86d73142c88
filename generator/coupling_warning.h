// underact-gen's weak-coupling warning (docs/coupling.md): the coupling index of the
// spec's own q_c (runtime/coupling/coupling_index.h: M_pd of eqs. (17), (20), made
// dimensionless) over the same seeded samples as `underact check`, from the generator's own M:
// the recursive mass matrix (recursive_model.h) with the spec's values baked in, evaluated in
// double precision at each sample. The generator does not link the runtime's model; both share
// the bottom layer runtime/coupling (the index, the sampler, the statistics).
#pragma once

#include <optional>
#include <string>

#include "description/robot_spec.h"
#include "runtime/coupling/coupling_stats.h"

namespace underact::gen {

/// The statistics of the spec's q_c over coupling::kDefaultSamples samples (kDefaultSeed).
coupling::CouplingStats spec_coupling(const description::RobotSpec& spec);

/// "FILE: warning: q_c = (a, b) is weakly coupled: …, see `underact check FILE`" where the
/// spec's q_c is weak (5th percentile below coupling::kNearSingular), else nothing. Arms without a
/// passive joint have nothing to check.
std::optional<std::string> weak_coupling_warning(const description::RobotSpec& spec);

}  // namespace underact::gen
