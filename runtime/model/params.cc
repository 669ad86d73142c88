#include "runtime/model/params.h"

namespace underact {

Params Params::from_spec(const description::RobotSpec& spec) {
  // TODO(issue 11, item 3): the general planar geometry is parsed but not yet modelled.
  if (spec.has_general_geometry())
    throw description::SpecError(spec.file, 0, 0,
                                 "axis -1, zero offsets and across offsets are not modelled yet");
  const int n = spec.dof();
  Params p;
  p.mass.resize(n);
  p.inertia.resize(n);
  p.length.resize(n);
  p.com.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& l = spec.joints[i].link;
    p.mass[i] = l.mass;
    p.inertia[i] = l.inertia;
    p.length[i] = l.length;
    p.com[i] = l.com;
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
