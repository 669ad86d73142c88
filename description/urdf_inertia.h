// The lumped inertia of a URDF's bodies: each body's links (a moving link and every link fixed
// to it) merged into one rigid body (masses add, the COM is their weighted mean, the inertias
// about the joint axis move to it by the parallel-axis theorem), with its lengths in the planar
// frame of its link (docs/spec.md, "URDF"). A link without mass, a bad <inertial> or a value
// beyond a spec's limits is a SpecError at its element.
#pragma once

#include <cstddef>
#include <optional>

#include "description/robot_spec.h"
#include "description/urdf_chain.h"
#include "description/yaml_node.h"

namespace underact::description::urdf_import {

/// Link k's values in its planar frame: mass, COM and inertia of body k (its links merged into
/// one rigid body), and the next joint (or the tip: `tip`, the overlay's `tip:`, if any).
LinkSpec lumped_link(const Chain& chain, std::size_t k, const std::optional<Node>& tip);

}  // namespace underact::description::urdf_import
