// What the benchmark programs share: the robots they time, the states they time them at, and
// their main().
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/model/params.h"

namespace underact::bench {

struct BenchRobot {
  description::RobotSpec spec;
  model::Params params;  ///< the spec's values
  const std::string& name() const { return spec.name; }
  int dof() const { return spec.dof(); }
};

/// uarm2 and arm3 from robots/ (Table 1), chain7 from bench/ (7 links), any other NAME from
/// robots/NAME.yaml or else robots/NAME.urdf (iiwa7: the spatial 7-DoF arm), in the source tree.
BenchRobot bench_robot(const std::string& name);

/// States drawn once, before a timing loop: a fixed, seeded set that the loop cycles through
/// (angles in [-pi, pi], velocities in [-3, 3] rad/s).
struct States {
  static constexpr std::size_t kCount = 64;  // a power of two: index with & (kCount - 1)
  std::vector<Eigen::VectorXd> q, qd;
  const Eigen::VectorXd& q_at(std::size_t i) const { return q[i & (kCount - 1)]; }
  const Eigen::VectorXd& qd_at(std::size_t i) const { return qd[i & (kCount - 1)]; }
};
States random_states(int n);

/// Google Benchmark's main with the benchmarks that register_all() registers at run time.
int run_benchmarks(int argc, char** argv, void (*register_all)());

}  // namespace underact::bench
