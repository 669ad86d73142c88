// The coupling index against an independent computation (matrix square roots from an
// eigendecomposition), its invariances, its bounds, and the admissible choices of q_c.
#include "runtime/coupling/coupling_index.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <catch2/catch.hpp>
#include <random>

using underact::coupling::admissible_choices;
using underact::coupling::coupling_index;
using underact::coupling::joint_coupling_index;
using underact::coupling::subsets;

namespace {

Eigen::MatrixXd random_spd(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  return A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::MatrixXd inv_sqrt(const Eigen::MatrixXd& S) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
         es.eigenvectors().transpose();
}

/// sigma_min(M_pp^-1/2 M_pd M_dd^-1/2) by symmetric square roots.
double reference_index(const Eigen::MatrixXd& M, const std::vector<int>& p,
                       const std::vector<int>& d) {
  const int k = static_cast<int>(p.size());
  Eigen::MatrixXd Mpp(k, k), Mdd(k, k), Mpd(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      Mpp(i, j) = M(p[i], p[j]);
      Mdd(i, j) = M(d[i], d[j]);
      Mpd(i, j) = M(p[i], d[j]);
    }
  const Eigen::MatrixXd C = inv_sqrt(Mpp) * Mpd * inv_sqrt(Mdd);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(C).singularValues().minCoeff();
}

}  // namespace

TEST_CASE("the joint coupling index equals sigma_min(M_pp^-1/2 M_pd M_dd^-1/2)", "[coupling]") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::MatrixXd M = random_spd(5, rng);
    CHECK(joint_coupling_index(M, {1}, {3}) ==
          Approx(std::abs(M(1, 3)) / std::sqrt(M(1, 1) * M(3, 3))).epsilon(1e-12));
    CHECK(joint_coupling_index(M, {1, 4}, {0, 2}) ==
          Approx(reference_index(M, {1, 4}, {0, 2})).epsilon(1e-10));
  }
}

TEST_CASE("the coupling index is dimensionless and bounded by 1", "[coupling]") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::MatrixXd M = random_spd(4, rng);
    // Other units per joint (D M D) or another scale of the arm leave it unchanged.
    const Eigen::Vector4d D(2.0, 0.1, 7.0, 1e3);
    const Eigen::MatrixXd MD = D.asDiagonal() * M * D.asDiagonal();
    const double c = joint_coupling_index(M, {0, 2}, {1, 3});
    CHECK(joint_coupling_index(MD, {0, 2}, {1, 3}) == Approx(c).epsilon(1e-10));
    CHECK(joint_coupling_index(1e-4 * M, {0, 2}, {1, 3}) == Approx(c).epsilon(1e-10));
    CHECK(c >= 0.0);
    CHECK(c < 1.0);
    // Scaling the columns of V does not change it either.
    Eigen::MatrixXd V = Eigen::MatrixXd::Random(4, 2);
    const double cv = coupling_index(M, {0, 2}, V);
    V.col(1) *= -30.0;
    CHECK(coupling_index(M, {0, 2}, V) == Approx(cv).epsilon(1e-10));
  }
}

TEST_CASE("a passive joint with no inertial coupling has index 0", "[coupling]") {
  Eigen::Matrix3d M;
  M << 2.0, 0.0, 0.3,  //
      0.0, 1.0, 0.0,   //
      0.3, 0.0, 1.5;
  CHECK(joint_coupling_index(M, {1}, {0}) == 0.0);
  CHECK(joint_coupling_index(M, {2}, {0}) == Approx(0.3 / std::sqrt(3.0)));
  // Fully actuated: nothing is inverted.
  CHECK(joint_coupling_index(M, {}, {}) == 1.0);
}

TEST_CASE("admissible choices: every passive joint plus r - p actuated ones", "[coupling]") {
  CHECK(subsets({0, 2, 3}, 2) == std::vector<std::vector<int>>{{0, 2}, {0, 3}, {2, 3}});
  CHECK(subsets({0, 1}, 0) == std::vector<std::vector<int>>{{}});
  CHECK(subsets({0, 1}, 3).empty());
  // A 3-link arm with its middle joint passive: q_c = (a, 1) for a in {0, 2}, q_d the other.
  const auto c = admissible_choices({0, 2}, {1});
  REQUIRE(c.size() == 2);
  CHECK(c[0].controlled == std::vector<int>{0, 1});
  CHECK(c[0].driving == std::vector<int>{2});
  CHECK(c[1].controlled == std::vector<int>{2, 1});
  CHECK(c[1].driving == std::vector<int>{0});
  // r = p: q_c is the passive joints alone.
  const auto e = admissible_choices({0, 2}, {1, 3});
  REQUIRE(e.size() == 1);
  CHECK(e[0].controlled == std::vector<int>{1, 3});
  CHECK(e[0].driving == std::vector<int>{0, 2});
  CHECK(admissible_choices({0}, {1, 2}).empty());  // r < p
}
