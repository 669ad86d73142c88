#include "runtime/rt/timing_stats.h"

#include <algorithm>
#include <cmath>

namespace underact::rt {

void TimingStats::record(std::int64_t jitter_ns) noexcept {
  const std::int64_t j = std::max<std::int64_t>(jitter_ns, 0);
  ++bins_[static_cast<std::size_t>(std::min<std::int64_t>(j / 1000, kBins - 1))];
  ++count_;
  max_ns_ = std::max(max_ns_, j);
}

double TimingStats::quantile_us(double q) const noexcept {
  if (count_ == 0) return 0.0;
  const long rank = std::max(1L, static_cast<long>(std::ceil(q * static_cast<double>(count_))));
  long seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= rank) return std::min(static_cast<double>(b + 1), max_us());
  }
  return max_us();
}

}  // namespace underact::rt
