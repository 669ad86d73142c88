#include "description/planar_form.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "description/plane.h"
#include "description/rigid_body.h"

namespace underact::description {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d vec(const std::array<double, 3>& v) { return Vector3d(v[0], v[1], v[2]); }

}  // namespace

std::optional<RobotSpec> planar_form(const RobotSpec& spatial) {
  const int n = spatial.dof();
  if (!spatial.spatial || n == 0) return std::nullopt;
  // Every link's rotation at q = 0 in the base frame, and every joint axis there.
  std::vector<Matrix3d> R(static_cast<std::size_t>(n));
  std::vector<Vector3d> axes(static_cast<std::size_t>(n));
  Matrix3d previous = Matrix3d::Identity();
  for (int k = 0; k < n; ++k) {
    const SpatialJointSpec& s = spatial.joints[k].spatial;
    if (s.type != JointType::revolute) return std::nullopt;
    R[k] = previous * rotation_matrix(s.origin);
    axes[k] = R[k] * vec(s.axis);
    if (angle_between_lines(axes[k], axes[0]) > kAxisParallelTolerance) return std::nullopt;
    previous = R[k];
  }
  const Plane plane = make_plane(axes[0]);
  RobotSpec planar = spatial;
  planar.spatial = false;
  planar.tip = Transform{};
  planar.gravity = plane.in_base(vec(spatial.gravity3));
  planar.controlled.clear();
  planar.cartesian.clear();
  double previous_angle = 0.0;
  for (int k = 0; k < n; ++k) {
    const SpatialJointSpec& s = spatial.joints[k].spatial;
    JointSpec& j = planar.joints[k];
    j.spatial = SpatialJointSpec{};
    j.axis = axes[k].dot(plane.normal) > 0.0 ? 1 : -1;
    const Vector3d ex = plane.reference(R[k]), ey = plane.normal.cross(ex);
    const double angle = plane.angle(ex);
    j.zero_offset = wrap_angle(angle - previous_angle);
    previous_angle = angle;
    // A vector of link k's frame, in the plane: (along, across) its reference direction.
    auto in_link = [&](const std::array<double, 3>& v) {
      const Vector3d d = plane.project(R[k] * vec(v));
      return std::array<double, 2>{d.dot(ex), d.dot(ey)};
    };
    const std::array<double, 2> com = in_link(s.com);
    const std::array<double, 2> next =
        in_link(k + 1 < n ? spatial.joints[k + 1].spatial.origin.xyz : spatial.tip.xyz);
    const Matrix3d I = R[k] * inertia_tensor(s.inertia) * R[k].transpose();
    LinkSpec& l = j.link;
    l.inertia = plane.normal.dot(I * plane.normal);
    l.com = com[0];
    l.com_across = com[1];
    l.length = next[0];
    l.length_across = next[1];
    if (!(l.inertia > 0.0) || l.inertia > kMaxInertia ||
        std::hypot(l.length, l.length_across) < 1e-12)
      return std::nullopt;
    for (double v : {l.com, l.com_across, l.length, l.length_across})
      if (std::abs(v) > kMaxLength) return std::nullopt;
  }
  return planar;
}

}  // namespace underact::description
