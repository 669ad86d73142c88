#include "description/plane.h"

#include <algorithm>

#include "description/units.h"

namespace underact::description {

double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  return std::min(angle, kPi - angle);
}

Eigen::Vector3d Plane::reference(const Eigen::Matrix3d& frame) const {
  const Eigen::Vector3d x = project(frame.col(0));
  return x.norm() >= 0.5 ? x.normalized() : project(frame.col(1)).normalized();
}

Plane make_plane(const Eigen::Vector3d& axis) {
  Plane p;
  p.normal = axis.normalized();
  const Eigen::Vector3d up = p.project(Eigen::Vector3d::UnitZ());
  if (up.norm() >= 0.5) {
    p.ey = up.normalized();
    p.ex = p.ey.cross(p.normal);
  } else {
    p.ex = p.project(Eigen::Vector3d::UnitX()).normalized();
    p.ey = p.normal.cross(p.ex);
  }
  return p;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace underact::description
