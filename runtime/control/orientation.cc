#include "runtime/control/orientation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace underact::control {

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  if (std::abs(R(2, 0)) >= 1.0 - 1e-12)  // gimbal lock: yaw carries the whole turn about z
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  Eigen::Quaterniond e(R_d * R.transpose());
  if (e.w() < 0.0) e.coeffs() = -e.coeffs();
  return 2.0 * e.w() * e.vec();
}

void rpy_angular_motion(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpy_dot,
                        const Eigen::Vector3d& rpy_ddot, Eigen::Vector3d& omega,
                        Eigen::Vector3d& omega_dot) {
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  // omega = roll_dot Rz Ry x + pitch_dot Rz y + yaw_dot z.
  Eigen::Matrix3d E;
  E << cy * cp, -sy, 0.0, sy * cp, cy, 0.0, -sp, 0.0, 1.0;
  const double pd = rpy_dot[1], yd = rpy_dot[2];
  Eigen::Matrix3d Ed;
  Ed << -sy * cp * yd - cy * sp * pd, -cy * yd, 0.0, cy * cp * yd - sy * sp * pd, -sy * yd, 0.0,
      -cp * pd, 0.0, 0.0;
  omega = E * rpy_dot;
  omega_dot = E * rpy_ddot + Ed * rpy_dot;
}

}  // namespace underact::control
