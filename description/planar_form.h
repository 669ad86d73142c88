// A spatial description of a planar arm read as the planar arm it is: a spec written in the
// spatial form (docs/spec.md, "Spatial arms") whose joints are all revolute about parallel axes
// is the planar spec of the same arm, so that it gets the planar model and kernels (fewer
// operations, the task coordinates x, y, phi), as a planar URDF does. The planar values are
// measured as the URDF reader measures them (description/plane.h; docs/spec.md, "Frames" of
// "URDF").
#pragma once

#include <optional>

#include "description/robot_spec.h"

namespace underact::description {

/// The planar spec of `spatial` (a spec with spatial = true, its joints read but its `control`
/// not yet), or nothing when it is not planar: a prismatic joint, an axis more than
/// kAxisParallelTolerance off joint 1's, or values the planar form cannot hold (a next joint on
/// a joint's axis, a zero moment about the normal). The plane's normal is joint 1's axis at
/// q = 0, the base frame's origin on it; each link's frame has its x axis along the link
/// frame's x projected on the plane (its y axis where x is within 30 degrees of the normal);
/// gravity is its component in the plane, the inertia each link's moment about the normal
/// through its COM; the tip is the tip frame's origin (its rotation is dropped: phi is the last
/// link frame's angle). Names, actuation, stops, torque limits and friction are kept.
std::optional<RobotSpec> planar_form(const RobotSpec& spatial);

}  // namespace underact::description
