// The one entry point for a robot description: a YAML spec (docs/spec.md), a URDF, or a YAML
// URDF overlay (docs/spec.md, "URDF"). Every command and loader that takes a spec reads it
// through this.
#pragma once

#include <string>

#include "description/robot_spec.h"

namespace underact::description {

/// True for a path read as a URDF: its extension is `.urdf` or `.xml` (any case).
bool is_urdf_path(const std::string& path);

/// Loads a robot description: a URDF by its extension, else YAML (a spec, or an overlay when
/// the map has the key `urdf`). Throws SpecError on any problem.
RobotSpec load_robot_description(const std::string& path);
/// The same from the file's text; `file` is its path (its extension chooses the format, its
/// folder is where an overlay's `urdf:` is relative to).
RobotSpec parse_robot_description(const std::string& text, const std::string& file);

/// Throws a SpecError at where `path` (a robot description) sets its name: the YAML `name:`,
/// or the URDF's `<robot>` element (an overlay without `name:` is its `urdf:` key).
[[noreturn]] void fail_at_name(const std::string& path, const std::string& message);

}  // namespace underact::description
