// Which joints of a URDF's chain are actuated (docs/spec.md, "URDF"): an overlay's `passive:`
// list, else the <ros2_control> blocks, else the <transmission> elements, else every joint. A
// block naming a joint the URDF does not have is a SpecError at its element.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "description/urdf_document.h"
#include "description/yaml_node.h"

namespace underact::description::urdf_import {

/// Actuated joints: the overlay's `passive:` list, else the `<ros2_control>` blocks (a joint
/// with a `<command_interface>` is actuated, every other one passive), else the `<transmission>`
/// elements (a joint of a transmission with an `<actuator>` is actuated), else every joint.
/// `joints`: the chain's moving joints in order; the result, one per joint. `source` is set,
/// for messages, to where the choice came from when the URDF's blocks made it.
std::vector<bool> actuation(const Document& doc, const std::vector<std::string>& joints,
                            const std::optional<Node>& passive, std::string& source);

}  // namespace underact::description::urdf_import
