#include "runtime/model/params.h"

namespace underact {

Params Params::sized(int n) {
  Params p;
  for (Eigen::VectorXd* v :
       {&p.mass, &p.inertia, &p.length, &p.com, &p.zero_offset, &p.length_across, &p.com_across})
    *v = Eigen::VectorXd::Zero(n);
  p.axis = Eigen::VectorXd::Ones(n);
  return p;
}

Params Params::from_spec(const description::RobotSpec& spec) {
  const int n = spec.dof();
  Params p = sized(n);
  for (int i = 0; i < n; ++i) {
    const auto& j = spec.joints[i];
    p.mass[i] = j.link.mass;
    p.inertia[i] = j.link.inertia;
    p.length[i] = j.link.length;
    p.com[i] = j.link.com;
    p.axis[i] = j.axis;
    p.zero_offset[i] = j.zero_offset;
    p.length_across[i] = j.link.length_across;
    p.com_across[i] = j.link.com_across;
  }
  p.gravity = {spec.gravity[0], spec.gravity[1]};
  return p;
}

Params Params::scaled(double delta) const {
  Params p = *this;
  p.mass *= delta;
  p.inertia *= delta;
  return p;
}

}  // namespace underact
