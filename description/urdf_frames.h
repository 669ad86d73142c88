// The frames of a URDF arm: a URDF pose as an isometry or a spec's Transform; the plane of
// motion in which the reader measures every vector and angle of the planar spec is
// description/plane.h's (docs/spec.md, "Frames").
#pragma once

#include <urdf_model/pose.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "description/plane.h"
#include "description/robot_spec.h"
#include "description/units.h"

namespace underact::description::urdf_import {

using Eigen::Vector3d;

/// A URDF pose (its quaternion normalised) as an isometry.
Eigen::Isometry3d to_isometry(const urdf::Pose& p);
/// Every number of the pose is finite.
bool finite(const urdf::Pose& p);
/// An isometry as a spec's Transform (a spatial arm's origins and tip).
Transform to_transform(const Eigen::Isometry3d& t);

}  // namespace underact::description::urdf_import
