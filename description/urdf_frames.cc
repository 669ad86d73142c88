#include "description/urdf_frames.h"

#include "description/rigid_body.h"

namespace underact::description::urdf_import {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

Transform to_transform(const Eigen::Isometry3d& t) {
  Transform x;
  for (int i = 0; i < 3; ++i) {
    x.xyz[i] = t.translation()[i];
    for (int j = 0; j < 3; ++j) x.rotation[3 * i + j] = t.linear()(i, j);
  }
  snap_unit_entries(x.rotation);  // a spatial arm's origins and tip: description/rigid_body.h
  return x;
}

}  // namespace underact::description::urdf_import
