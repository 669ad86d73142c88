#include "runtime/model/partition.h"

#include <algorithm>

namespace underact::model {

Partition Partition::from_spec(const description::RobotSpec& spec) {
  Partition part;
  part.n = spec.dof();
  part.actuated = spec.actuated_joints();
  part.passive = spec.passive_joints();
  part.controlled = spec.controlled;
  part.driving = spec.driving_joints();
  part.cartesian = spec.cartesian;
  part.spatial = spec.spatial;
  if (part.has_cartesian() && !part.spatial)  // x_p of eq. (9): planar arms only
    for (int c = 0; c < part.n; ++c)
      if (std::find(part.cartesian.begin(), part.cartesian.end(), c) == part.cartesian.end())
        part.cartesian_passive.push_back(c);
  return part;
}

}  // namespace underact::model
