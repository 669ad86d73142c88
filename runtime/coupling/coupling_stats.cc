#include "runtime/coupling/coupling_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "runtime/coupling/configuration_sampler.h"

namespace underact::coupling {

namespace {
/// The nearest-rank quantile: the ceil(f N)-th smallest of the sorted v.
double quantile(const std::vector<double>& sorted, double f) {
  const auto n = static_cast<double>(sorted.size());
  const auto k = static_cast<std::size_t>(std::max(1.0, std::ceil(f * n)));
  return sorted[std::min(k, sorted.size()) - 1];
}

/// rank()'s order of coupling statistics: the 5th percentile, then the median, then the
/// minimum, higher first.
bool index_above(const CouplingStats& x, const CouplingStats& y) {
  if (x.p5 != y.p5) return x.p5 > y.p5;
  if (x.median != y.median) return x.median > y.median;
  return x.min > y.min;
}

/// min, nearest-rank 5th percentile and median of `v` (N > 0), and the share below `threshold`.
struct Summary {
  double min, p5, median, below;
};
Summary summary_of(std::vector<double> v, double threshold) {
  std::sort(v.begin(), v.end());
  const auto below = std::lower_bound(v.begin(), v.end(), threshold) - v.begin();
  return {v.front(), quantile(v, 0.05), quantile(v, 0.5),
          static_cast<double>(below) / static_cast<double>(v.size())};
}
}  // namespace

CouplingStats summarize(std::vector<double> v) {
  CouplingStats s;
  s.samples = static_cast<int>(v.size());
  if (v.empty()) return s;
  const Summary x = summary_of(std::move(v), kNearSingular);
  s.min = x.min, s.p5 = x.p5, s.median = x.median, s.near_singular = x.below;
  return s;
}

AuthorityStats summarize_authority(std::vector<double> v) {
  AuthorityStats s;
  s.samples = static_cast<int>(v.size());
  if (v.empty()) return s;
  const Summary x = summary_of(std::move(v), 1.0);
  s.min = x.min, s.p5 = x.p5, s.median = x.median, s.short_share = x.below;
  return s;
}

CouplingStats sample_coupling(const std::vector<std::array<double, 2>>& ranges, int samples,
                              std::uint64_t seed,
                              const std::function<double(const Eigen::VectorXd& q)>& index_at) {
  ConfigurationSampler sampler(ranges, seed);
  Eigen::VectorXd q(static_cast<Eigen::Index>(ranges.size()));
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    sampler.next(q);
    values.push_back(index_at(q));
  }
  return summarize(std::move(values));
}

std::vector<int> rank(const std::vector<CouplingStats>& stats) {
  std::vector<int> order(stats.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return index_above(stats[a], stats[b]); });
  return order;
}

bool ranks_above(const CouplingStats& a_stats, const AuthorityStats& a_authority,
                 const CouplingStats& b_stats, const AuthorityStats& b_authority) {
  if (a_authority.enough() != b_authority.enough()) return a_authority.enough();
  return index_above(a_stats, b_stats);
}

std::vector<int> rank(const std::vector<CouplingStats>& stats,
                      const std::vector<AuthorityStats>& authority) {
  std::vector<int> order(stats.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return ranks_above(stats[a], authority[a], stats[b], authority[b]);
  });
  return order;
}

}  // namespace underact::coupling
