// Joint configurations drawn uniformly and reproducibly over the joint ranges, for the coupling
// check (`underact check`) and underact-gen's weak-coupling warning, which must see the same
// samples.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace underact::coupling {

inline constexpr std::uint64_t kDefaultSeed = 20260101;  ///< `underact check --seed`
inline constexpr int kDefaultSamples = 2000;             ///< `underact check --samples`

/// q_i uniform in [lo_i, hi_i) from std::mt19937_64 seeded with `seed`: each coordinate takes
/// the generator's next 64-bit word w and maps it as lo + (hi - lo) (w >> 11) 2^-53, so the
/// samples are the same on every platform (std::uniform_real_distribution is not specified
/// bit for bit).
class ConfigurationSampler {
 public:
  ConfigurationSampler(std::vector<std::array<double, 2>> ranges, std::uint64_t seed);
  /// The next configuration (dim: the number of ranges).
  void next(Eigen::Ref<Eigen::VectorXd> q);

 private:
  std::vector<std::array<double, 2>> ranges_;
  std::mt19937_64 rng_;
};

}  // namespace underact::coupling
