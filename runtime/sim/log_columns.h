// The names of the columns of trajectory logs (simulate's trajectory.csv, the real-time
// controller's log.csv), built from one place so that both name a quantity the same way:
//   t, <joint>..., qdot_<joint>..., tau_<actuated>..., s1..sr, brake_<passive>..., ...
#pragma once

#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/model/partition.h"

namespace underact::sim {

class LogColumns {
 public:
  /// `joints`: the n joints' names, in spec order.
  LogColumns(std::vector<std::string> joints, const model::Partition& partition)
      : joints_(std::move(joints)), part_(partition) {}
  /// The joints' names of a robot spec.
  static std::vector<std::string> joint_names(const description::RobotSpec& robot);

  /// t, the joint angles (the joints' names), then `qdot_<name>` for each joint.
  LogColumns& time_and_state();
  /// `<prefix><name>` for each actuated joint (tau_, applied_).
  LogColumns& actuated(const char* prefix);
  /// `<prefix><name>` for each passive joint (brake_, hold_).
  LogColumns& passive(const char* prefix);
  /// `<prefix><name>` for each joint (ref_).
  LogColumns& joints(const char* prefix);
  /// s1..sr: the active sliding surfaces.
  LogColumns& surfaces();
  /// x, y, phi: the tip.
  LogColumns& tip();
  /// ref_x, ref_y, ref_phi for the active task coordinates.
  LogColumns& task_references();
  LogColumns& add(std::string name);

  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> joints_;
  const model::Partition& part_;
  std::vector<std::string> names_;
};

}  // namespace underact::sim
