// The partitions of the paper: active/passive joints (eq. 2), driving/controlled joints (eq. 5)
// and active/passive task coordinates (eq. 9), as index lists taken from a robot spec.
#pragma once

#include <vector>

#include "description/robot_spec.h"

namespace underact::model {

struct Partition {
  int n = 0;                    ///< joints
  std::vector<int> actuated;    ///< q_a, eq. (2): r actuated joints, spec order (tau_a's order)
  std::vector<int> passive;     ///< q_p, eq. (2): p passive joints, spec order
  std::vector<int> controlled;  ///< q_c, eq. (5): r joints, the order of qc_dd
  std::vector<int> driving;     ///< q_d, eq. (5): p actuated joints not in q_c, spec order
  std::vector<int>
      cartesian;  ///< x_a, eq. (9): r indices into (x, y, phi), spatial (x, y, z); empty if n > 3
  std::vector<int>
      cartesian_passive;  ///< x_p, eq. (9): the other n - r of the first n coordinates
                          ///< (planar arms; spatial arms solve eq. (12) in joint space)
  bool spatial = false;   ///< a spatial arm: J has 6 rows (docs/spec.md, "Spatial arms")

  int r() const { return static_cast<int>(actuated.size()); }
  int p() const { return static_cast<int>(passive.size()); }
  bool has_cartesian() const { return !cartesian.empty(); }

  static Partition from_spec(const description::RobotSpec& spec);
};

}  // namespace underact::model
