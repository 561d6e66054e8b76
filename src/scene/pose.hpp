#pragma once
// Posing the hierarchy at a moment: every node's local TRS composed down from its
// root into a world transform. Interpolation of local poses happens first (per
// node), composition second, so animated parents carry their children.

#include <vector>

#include "scene/scene.hpp"

namespace quatray {

struct PosedNode {
  Trs local;              ///< parent_from_local as TRS
  Quat world_rotation;    ///< q_parent_world · q_local (exact for uniform scales)
  Mat4 world_from_local;  ///< parent_world_from_parent · T · R · S
};

/// The pose of every node at `time` seconds, indexed like scene.nodes.
std::vector<PosedNode> pose(const Scene& scene, double time);

}  // namespace quatray
