// MJCF, MuJoCo's XML model format, of a robot spec: the arm as a chain of hinges in MuJoCo's
// x-y plane, for MuJoCo's viewer and as an independent check of underact's dynamics
// (`underact export SPEC --mjcf FILE`; what maps to what is in docs/cli.md, "MJCF export").
#pragma once

#include <string>

#include "description/robot_spec.h"

namespace underact::description {

/// The MJCF text of `spec`: one body per link (frame, COM and inertia as docs/spec.md's
/// "Frames"), a hinge about +z (axis 1) or -z (axis -1) per joint with the spec's friction,
/// a motor on each actuated joint, a tip site, gravity in the plane.
std::string mjcf_model(const RobotSpec& spec);

}  // namespace underact::description
