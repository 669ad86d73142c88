// URDF import (docs/spec.md, "URDF" and "Spatial arms"): a serial chain of revolute,
// continuous and prismatic joints (planar when every joint is revolute or continuous and their
// axes are parallel, spatial otherwise), read through urdfdom (the values) and TinyXML, the parser
// urdfdom is built on (each element's line, and the <transmission> and <ros2_control> blocks
// urdfdom does not keep), into the same validated RobotSpec a YAML spec gives. Every error is a
// SpecError naming the file, the element and its line and column. The entry point: it composes the
// document (urdf_document.h), the chain (urdf_chain.h) in its frames (urdf_frames.h), the
// actuation (urdf_actuation.h), the lumped inertia (urdf_inertia.h) and the overlay
// (urdf_overlay.h).
#pragma once

#include <string>

#include "description/robot_spec.h"
#include "description/yaml_node.h"

namespace underact::description {

/// World gravity of a URDF arm when no overlay sets it: the URDF root frame's -z, m/s².
inline constexpr double kUrdfGravity = 9.81;

/// Reads a URDF (its text) with the defaults of docs/spec.md, "URDF"; `file` names it in
/// messages.
RobotSpec parse_urdf(const std::string& xml, const std::string& file);

/// True when a YAML document is a URDF overlay: a map with the key `urdf`.
bool is_urdf_overlay(const Node& root);
/// Reads a URDF overlay (a YAML map: `urdf: PATH` and the choices a URDF does not hold) and
/// the URDF it names.
RobotSpec read_urdf_overlay(const Node& root);

/// Throws a SpecError at the `<robot>` element of a URDF (its text) that parsed before.
[[noreturn]] void fail_at_urdf_robot(const std::string& xml, const std::string& file,
                                     const std::string& message);

/// The C prefix of a URDF robot's name: lower-cased, every character outside [a-z0-9_] made
/// `_`, `urdf_` put before one that does not start with a letter (`robot` for an empty name).
std::string sanitise_spec_name(const std::string& urdf_name);

}  // namespace underact::description
