// The plane a planar arm moves in, whichever way its description is written (a URDF, or the
// spatial form of a YAML spec: docs/spec.md, "Frames" of "URDF"): its normal (joint 1's axis)
// and the base frame's x and y axes in it, in which every vector and angle of the planar spec is
// measured; the test that a set of joint axes is planar; angles wrapped.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace underact::description {

/// The largest angle (rad) between two joint axes that still counts as parallel: 1e-4 rad
/// passes an rpy of 1.5708 written for pi/2 (3.7e-6 off), and not 1.57 (8e-4 off).
inline constexpr double kAxisParallelTolerance = 1e-4;

/// The angle (rad, in [0, pi/2]) between the lines of two non-zero directions: 0 when they are
/// parallel or antiparallel.
double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The plane of motion: its normal (joint 1's axis) and the base frame's x and y axes, all in
/// the frame the description's poses are in (a URDF's root frame, a spec's base frame).
struct Plane {
  Eigen::Vector3d normal, ex, ey;
  Eigen::Vector3d project(const Eigen::Vector3d& v) const { return v - v.dot(normal) * normal; }
  /// A vector's components (x, y) in the base frame.
  std::array<double, 2> in_base(const Eigen::Vector3d& v) const { return {v.dot(ex), v.dot(ey)}; }
  double angle(const Eigen::Vector3d& v) const { return std::atan2(v.dot(ey), v.dot(ex)); }
  /// A link's reference direction in the plane, from its frame's rotation: the frame's x axis
  /// projected on the plane, or its y axis when x lies within 30 degrees of the normal (projects
  /// shorter than 1/2; then y does not). Unit.
  Eigen::Vector3d reference(const Eigen::Matrix3d& frame) const;
};

/// The plane normal to `axis` (joint 1's). Viewed from where joint 1's axis points (the axis
/// towards the viewer), counter-clockwise positive: y is the world's up (the frame's +z)
/// projected on the plane, unless the plane lies within 30 degrees of horizontal; then x is the
/// frame's x projected on it.
Plane make_plane(const Eigen::Vector3d& axis);

/// `a` wrapped into (-pi, pi].
double wrap_angle(double a);

}  // namespace underact::description
