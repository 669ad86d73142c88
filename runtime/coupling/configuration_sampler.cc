#include "runtime/coupling/configuration_sampler.h"

namespace underact::coupling {

ConfigurationSampler::ConfigurationSampler(std::vector<std::array<double, 2>> ranges,
                                           std::uint64_t seed)
    : ranges_(std::move(ranges)), rng_(seed) {}

void ConfigurationSampler::next(Eigen::Ref<Eigen::VectorXd> q) {
  for (std::size_t i = 0; i < ranges_.size(); ++i) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    q[static_cast<Eigen::Index>(i)] = ranges_[i][0] + (ranges_[i][1] - ranges_[i][0]) * u;
  }
}

}  // namespace underact::coupling
