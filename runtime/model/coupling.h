// The coupling check of `underact check` (docs/coupling.md): for every admissible q_c
// (every passive joint plus r - p actuated ones), the dimensionless coupling index of the M_pd
// that eqs. (17) and (20) invert, and for every choice of x_a (n <= 3) that of the M_p K_p that
// eq. (12) inverts (runtime/coupling/coupling_index.h), over seeded samples of the joint ranges,
// summarised and ranked (runtime/coupling/coupling_stats.h); in joint space also the torque
// authority of the driving joints against gravity (runtime/coupling/torque_authority.h), which
// the ranking puts first. M, the gravity torques and J come from the numeric model at the
// spec's parameters, the torque limits from the spec.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/coupling/configuration_sampler.h"
#include "runtime/coupling/coupling_index.h"
#include "runtime/coupling/coupling_stats.h"
#include "runtime/coupling/torque_authority.h"
#include "runtime/model/params.h"

namespace underact::model {

struct CouplingOptions {
  int samples = coupling::kDefaultSamples;
  std::uint64_t seed = coupling::kDefaultSeed;
};

/// One choice of q_c (joint space) or x_a (Cartesian) and its statistics.
struct CouplingChoice {
  std::vector<int> controlled;  ///< q_c (joint indices) or x_a (indices into x, y, phi)
  std::vector<int> driving;     ///< q_d (joint space; empty for a Cartesian choice)
  coupling::CouplingStats stats;
  coupling::AuthorityStats authority;  ///< joint space only (default-constructed for x_a)
};

struct CouplingReport {
  std::vector<CouplingChoice> joint;  ///< admissible_choices() order
  std::vector<int> joint_rank;        ///< indices into `joint`, best first (authority, then index)
  std::vector<CouplingChoice> cartesian;  ///< every r of the first n of (x, y, phi); n <= 3
  std::vector<int> cartesian_rank;
};

/// The sampling ranges of the spec's joints (JointSpec::range()).
std::vector<std::array<double, 2>> joint_ranges(const description::RobotSpec& spec);

/// The joint-space index of one choice over the samples: M_pd of eqs. (17), (20) for
/// q_d = `driving`.
coupling::CouplingStats joint_coupling(const description::RobotSpec& spec, const Params& params,
                                       const std::vector<int>& driving,
                                       const CouplingOptions& options = {});

/// The torque limits of the driving joints `driving` (the spec's `torque_limit`; a joint
/// without one: description::kMaxTorque, the largest a spec accepts).
Eigen::VectorXd driving_torque_limits(const description::RobotSpec& spec,
                                      const std::vector<int>& driving);

/// The torque authority of one choice over the same samples as joint_coupling: the driving
/// joints' limits against gravity (b at q̇ = 0, with params' gravity), eqs. (1), (5).
coupling::AuthorityStats joint_authority(const description::RobotSpec& spec, const Params& params,
                                         const std::vector<int>& driving,
                                         const CouplingOptions& options = {});

/// The Cartesian index of one choice of x_a (indices into (x, y, phi), r of the first n): M_p K_p
/// of eq. (12), K = J_n^-1 (eq. 8); 0 where J_n is singular.
coupling::CouplingStats cartesian_coupling(const description::RobotSpec& spec, const Params& params,
                                           const std::vector<int>& x_a,
                                           const CouplingOptions& options = {});

/// The names of a choice: joint names, or task coordinate names (x, y, phi) for `cartesian`.
std::vector<std::string> choice_names(const description::RobotSpec& spec,
                                      const std::vector<int>& choice, bool cartesian = false);
/// Two choices with the same members (the order inside q_c is only the order of its gains).
bool same_choice(std::vector<int> a, std::vector<int> b);

/// Whether joint choice `a` of `report` ranks strictly above choice `b` (indices into
/// report.joint; coupling::ranks_above).
bool joint_ranks_above(const CouplingReport& report, int a, int b);

/// Every choice, ranked.
CouplingReport check_coupling(const description::RobotSpec& spec, const Params& params,
                              const CouplingOptions& options = {});

}  // namespace underact::model
