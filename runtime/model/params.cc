#include "runtime/model/params.h"

namespace underact::model {

bool SpatialGeometry::operator==(const SpatialGeometry& o) const {
  if (type != o.type || axis != o.axis || origin.size() != o.origin.size() ||
      tip.matrix() != o.tip.matrix())
    return false;
  for (std::size_t i = 0; i < origin.size(); ++i)
    if (origin[i].matrix() != o.origin[i].matrix()) return false;
  return true;
}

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
  if (spec.spatial) {
    auto g = std::make_shared<SpatialGeometry>();
    g->axis.resize(3, n);
    p.com3.resize(3, n);
    p.inertia3.resize(6, n);
    auto to_isometry = [](const description::Transform& t) {
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.linear() =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(t.rotation.data());
      x.translation() = Eigen::Map<const Eigen::Vector3d>(t.xyz.data());
      return x;
    };
    for (int i = 0; i < n; ++i) {
      const auto& s = spec.joints[i].spatial;
      g->type.push_back(s.type);
      g->origin.push_back(to_isometry(s.origin));
      g->axis.col(i) = Eigen::Map<const Eigen::Vector3d>(s.axis.data());
      p.com3.col(i) = Eigen::Map<const Eigen::Vector3d>(s.com.data());
      p.inertia3.col(i) = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(s.inertia.data());
    }
    g->tip = to_isometry(spec.tip);
    p.geometry = std::move(g);
    p.gravity3 = Eigen::Map<const Eigen::Vector3d>(spec.gravity3.data());
    p.gravity.setZero();
  }
  return p;
}

Params Params::scaled(double delta) const {
  Params p = *this;
  p.mass *= delta;
  p.inertia *= delta;
  p.inertia3 *= delta;
  return p;
}

}  // namespace underact::model
