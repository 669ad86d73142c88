// The tip's orientation as task coordinates of a spatial arm (docs/spatial.md, "Control"):
// roll, pitch, yaw of the tip frame in the base frame, R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's
// rpy), as the reference's parametrisation; the error of a rotation R against a desired R_d as
// the vector part of the error quaternion, and the angular velocity and acceleration of an rpy
// reference. The Cartesian law (12) uses the Jacobian's angular rows for these coordinates:
// their "velocity" is the tip's angular velocity omega, not the rpy rates. Fixed-size,
// allocation-free.
#pragma once

#include <Eigen/Core>

namespace underact::control {

/// R = Rz(rpy[2]) Ry(rpy[1]) Rx(rpy[0]).
Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy);
/// The rpy of R (pitch in [-pi/2, pi/2]; at pitch = ±pi/2 roll is taken as 0).
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R);
/// e_o = 2 eta eps of the unit quaternion (eta, eps) of R_d R^T with eta >= 0, R_d R^T the
/// rotation (base frame) that takes R to R_d: e_o = sin(angle) axis, the rotation vector for
/// small errors (and 0 again at a half turn, the parametrisation's one blind spot).
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R);
/// omega = E(rpy) rpy_dot, the angular velocity (base frame) of R(rpy(t)), and its derivative
/// omega_dot = E rpy_ddot + Edot rpy_dot.
void rpy_angular_motion(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpy_dot,
                        const Eigen::Vector3d& rpy_ddot, Eigen::Vector3d& omega,
                        Eigen::Vector3d& omega_dot);

}  // namespace underact::control
