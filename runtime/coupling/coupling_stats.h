// The statistics of a coupling index and of a torque authority (torque_authority.h) over
// sampled configurations, the thresholds that call a partition weak or short of authority, and
// the ranking rule of `underact check` (docs/coupling.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace underact::coupling {

/// A configuration counts as near singular where the index is below this. For p = 1 the
/// driving acceleration eq. (17) asks for, per unit of passive acceleration, is
/// sqrt(M_pp / M_dd) / c (b aside): below c = 0.05 that is more than 20 times what a rigidly
/// coupled pair (c = 1) would need (docs/coupling.md).
inline constexpr double kNearSingular = 0.05;

struct CouplingStats {
  int samples = 0;
  double min = 0.0, p5 = 0.0, median = 0.0;  ///< of the index over the samples
  double near_singular = 0.0;                ///< fraction of the samples with index < kNearSingular
  /// Weakly coupled: more than one configuration in 20 of the range is near singular (the 5th
  /// percentile is below kNearSingular). underact-gen warns, and a failed run says so.
  bool weak() const { return p5 < kNearSingular; }
};

/// The torque authority a(q) of a choice (torque_authority.h) over the samples.
struct AuthorityStats {
  int samples = 0;
  double min = 0.0, p5 = 0.0, median = 0.0;  ///< of a over the samples (+inf: unbounded)
  double short_share = 0.0;                  ///< fraction of the samples with a < 1
  /// Enough authority: the driving joints' limits overcome gravity at 95 % of the range or more
  /// (the 5th percentile of a is at least 1).
  bool enough() const { return p5 >= 1.0; }
};

/// min, nearest-rank 5th percentile (the ceil(0.05 N)-th smallest) and median (the
/// ceil(0.5 N)-th smallest), and the near-singular fraction of `values` (N > 0).
CouplingStats summarize(std::vector<double> values);
/// The same statistics of torque authorities, with the share below 1.
AuthorityStats summarize_authority(std::vector<double> values);

/// The index at `samples` configurations drawn by ConfigurationSampler(ranges, seed).
CouplingStats sample_coupling(const std::vector<std::array<double, 2>>& ranges, int samples,
                              std::uint64_t seed,
                              const std::function<double(const Eigen::VectorXd& q)>& index_at);

/// The ranking of `underact check`: by the 5th percentile (the coupling the arm can count on
/// over 95 % of its range), higher first; ties by the median, then the minimum, then the order
/// given. Returns indices into `stats`.
std::vector<int> rank(const std::vector<CouplingStats>& stats);
/// The ranking of `underact check` in joint space: the choices with enough torque authority
/// (AuthorityStats::enough()) first, then each group as rank() orders it. `authority` is
/// parallel to `stats`.
std::vector<int> rank(const std::vector<CouplingStats>& stats,
                      const std::vector<AuthorityStats>& authority);
/// Whether `rank(stats, authority)` puts choice `a` strictly above choice `b` (false for a tie
/// on every key).
bool ranks_above(const CouplingStats& a_stats, const AuthorityStats& a_authority,
                 const CouplingStats& b_stats, const AuthorityStats& b_authority);

}  // namespace underact::coupling
