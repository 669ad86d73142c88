// The torque authority a = sigma_min(G T) / |h| (runtime/coupling/torque_authority.h) on mass
// matrices small enough to invert by hand, and the ranking that puts enough authority first.
#include "runtime/coupling/torque_authority.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/coupling/coupling_stats.h"

using namespace underact::coupling;

TEST_CASE("torque authority of a 2-link arm with a passive joint 2, by hand", "[coupling]") {
  // M = [3 1; 1 2], g = (4, 1), q_d = joint 1 (limit 5), q_p = joint 2. S = (2, 1):
  // M_SS = [2 1; 1 3], M_SS^-1 = [3 -1; -1 2] / 5, so G = -1/5, G T = -1, and
  // h = (3 g_2 - g_1) / 5 = -1/5: a = 1 / (1/5) = 5 (for p = 1: |M_pd| T / |M_dd g_p - M_pd g_d|).
  Eigen::MatrixXd M(2, 2);
  M << 3, 1, 1, 2;
  const Eigen::Vector2d g(4, 1);
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(1, 5.0);
  CHECK(torque_authority(M, g, {1}, {0}, limit) == Approx(5.0).epsilon(1e-12));
  // Linear in the limit; unchanged when M, g and the limit scale together; 1 / delta when M and
  // g scale by delta (the same limit moves a heavier arm less).
  CHECK(torque_authority(M, g, {1}, {0}, 2.0 * limit) == Approx(10.0).epsilon(1e-12));
  CHECK(torque_authority(1.7 * M, 1.7 * g, {1}, {0}, 1.7 * limit) == Approx(5.0).epsilon(1e-12));
  CHECK(torque_authority(1.3 * M, 1.3 * g, {1}, {0}, limit) == Approx(5.0 / 1.3).epsilon(1e-12));
  // Gravity that asks nothing of the passive joint: h = (3 g_2 - g_1) / 5 = 0.
  CHECK(std::isinf(torque_authority(M, Eigen::Vector2d(3, 1), {1}, {0}, limit)));
  // No passive joint: nothing to drive.
  CHECK(std::isinf(torque_authority(M, g, {}, {}, Eigen::VectorXd())));
}

TEST_CASE("torque authority with p = 2 is the smallest singular value over the demand",
          "[coupling]") {
  // Joints 0, 1 passive, driven by 2, 3; the actuated joint 4 of q_c is held (its row and
  // column drop out). M_SS = [I B; B I] with B = diag(0.5, 0.25): M_SS^-1's passive-driving
  // block is -B (I - B^2)^-1 = diag(-2/3, -4/15).
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(5, 5);
  M(0, 2) = M(2, 0) = 0.5;
  M(1, 3) = M(3, 1) = 0.25;
  M(4, 0) = M(0, 4) = 0.3;  // held at rest: no effect
  Eigen::VectorXd g = Eigen::VectorXd::Zero(5);
  g[0] = 1.0;  // h = ((I - B^2)^-1 g_p)_p = (4/3, 0)
  g[4] = 7.0;
  const Eigen::Vector2d limit(1.0, 10.0);
  // G T = diag(-2/3, -8/3): sigma_min = 2/3; a = (2/3) / (4/3) = 0.5.
  CHECK(torque_authority(M, g, {0, 1}, {2, 3}, limit) == Approx(0.5).epsilon(1e-12));
  // Uncoupled: G = 0, no authority at all.
  CHECK(torque_authority(Eigen::MatrixXd::Identity(4, 4), Eigen::Vector4d(1, 1, 0, 0), {0, 1},
                         {2, 3}, limit) == 0.0);
}

TEST_CASE("rank puts the choices with enough torque authority first, then by the index",
          "[coupling]") {
  CouplingStats strong, weak;
  strong.p5 = 0.3;
  weak.p5 = 0.1;
  AuthorityStats enough, short_of;
  enough.p5 = 1.5;
  short_of.p5 = 0.7;
  CHECK(!short_of.enough());
  CHECK(enough.enough());
  // The higher index without the authority ranks second.
  CHECK(rank({strong, weak}, {short_of, enough}) == std::vector<int>{1, 0});
  CHECK(rank({strong, weak}, {enough, enough}) == std::vector<int>{0, 1});
  CHECK(rank({weak, strong}, {short_of, short_of}) == std::vector<int>{1, 0});
  CHECK(ranks_above(weak, enough, strong, short_of));
  CHECK(!ranks_above(strong, enough, strong, enough));  // a tie
  const AuthorityStats a = summarize_authority({0.5, 2.0, 3.0, 0.9});
  CHECK(a.min == 0.5);
  CHECK(a.p5 == 0.5);
  CHECK(a.median == 0.9);
  CHECK(a.short_share == 0.5);
}
