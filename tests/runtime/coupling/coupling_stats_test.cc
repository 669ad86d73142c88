// The statistics (nearest-rank percentiles), the ranking rule and the seeded sampler.
#include "runtime/coupling/coupling_stats.h"

#include <catch2/catch.hpp>
#include <numeric>

#include "runtime/coupling/configuration_sampler.h"

using namespace underact::coupling;

TEST_CASE("summarize: minimum, nearest-rank 5th percentile and median, near-singular share",
          "[coupling]") {
  std::vector<double> v(100);
  std::iota(v.begin(), v.end(), 1.0);  // 1 ... 100, shuffled below
  std::reverse(v.begin(), v.end());
  for (double& x : v) x /= 1000.0;  // 0.001 ... 0.1
  const CouplingStats s = summarize(v);
  CHECK(s.samples == 100);
  CHECK(s.min == 0.001);
  CHECK(s.p5 == 0.005);            // the 5th smallest
  CHECK(s.median == 0.05);         // the 50th smallest
  CHECK(s.near_singular == 0.49);  // 0.001 ... 0.049 are below 0.05
  CHECK(s.weak());
  const CouplingStats one = summarize({0.7});
  CHECK(one.p5 == 0.7);
  CHECK(one.median == 0.7);
  CHECK(one.near_singular == 0.0);
  CHECK(!one.weak());
}

TEST_CASE("rank: by the 5th percentile, then the median, then the minimum", "[coupling]") {
  std::vector<CouplingStats> s(4);
  s[0].p5 = 0.2, s[0].median = 0.5, s[0].min = 0.1;
  s[1].p5 = 0.3, s[1].median = 0.4, s[1].min = 0.1;
  s[2].p5 = 0.2, s[2].median = 0.6, s[2].min = 0.0;
  s[3].p5 = 0.2, s[3].median = 0.6, s[3].min = 0.05;
  CHECK(rank(s) == std::vector<int>{1, 3, 2, 0});
}

TEST_CASE("the sampler is uniform over the ranges and repeats with its seed", "[coupling]") {
  ConfigurationSampler a({{-1.0, 1.0}, {0.5, 0.75}}, 42), b({{-1.0, 1.0}, {0.5, 0.75}}, 42),
      c({{-1.0, 1.0}, {0.5, 0.75}}, 43);
  Eigen::VectorXd qa(2), qb(2), qc(2);
  double mean0 = 0.0;
  bool differs = false;
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    a.next(qa);
    b.next(qb);
    c.next(qc);
    CHECK((qa.array() == qb.array()).all());
    differs = differs || (qa.array() != qc.array()).any();
    CHECK(qa[0] >= -1.0);
    CHECK(qa[0] < 1.0);
    CHECK(qa[1] >= 0.5);
    CHECK(qa[1] < 0.75);
    mean0 += qa[0] / N;
  }
  CHECK(differs);
  CHECK(std::abs(mean0) < 4.0 * (2.0 / std::sqrt(12.0)) / std::sqrt(N));  // 4 sigma of the mean
}

TEST_CASE("sample_coupling summarises the index at the sampled configurations", "[coupling]") {
  // index(q) = q: uniform on [0, 1), so p5 ~ 0.05 and the median ~ 0.5.
  const CouplingStats s = sample_coupling({{0.0, 1.0}}, 4000, kDefaultSeed,
                                          [](const Eigen::VectorXd& q) { return q[0]; });
  CHECK(s.samples == 4000);
  CHECK(s.p5 == Approx(0.05).margin(0.015));
  CHECK(s.median == Approx(0.5).margin(0.03));
  CHECK(s.near_singular == Approx(0.05).margin(0.015));
}
