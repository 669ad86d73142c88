// Release jitter of a periodic task (wake-up time minus release time) as a histogram of 1 µs
// bins, preallocated, so that recording a sample allocates nothing; quantiles come from the
// bins, the maximum is exact.
#pragma once

#include <cstdint>
#include <vector>

namespace underact::rt {

class TimingStats {
 public:
  static constexpr int kBins = 20000;  ///< 1 µs bins up to 20 ms; later samples go in the last

  TimingStats() : bins_(kBins, 0) {}
  void record(std::int64_t jitter_ns) noexcept;
  long samples() const noexcept { return count_; }
  /// The q-quantile (0..1) in µs (to the bin's upper edge); 0 with no sample.
  double quantile_us(double q) const noexcept;
  double max_us() const noexcept { return max_ns_ * 1e-3; }

 private:
  std::vector<std::uint32_t> bins_;
  long count_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace underact::rt
