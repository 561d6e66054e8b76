#pragma once
// Posing the hierarchy at a moment: each node's local pose is interpolated from its
// keys (and spin) first, then composed down from its root, so animated parents carry
// their children.

#include <vector>

#include "scene/scene.hpp"

namespace quatray {

struct PosedNode {
  Quat local_rotation{1, 0, 0, 0};  ///< unit (the nearest one under matrix interpolation)
  Mat3 parent_from_local_rotation{
      1.0};  ///< what turns the node: a rotation, except under matrix interpolation
  Vec3 local_translation{0.0};
  Vec3 local_scale{1.0};
  Quat world_rotation{1, 0, 0, 0};  ///< q_parent_world · q_local (exact for uniform scales)
  Mat4 world_from_local{1.0};       ///< parent's world_from_local · T · R · S
};

/// The local pose of one node at `time` seconds (world fields left at identity).
PosedNode local_pose(const Scene& scene, const Node& node, double time);

/// The pose of every node at `time` seconds, indexed like scene.nodes.
std::vector<PosedNode> pose(const Scene& scene, double time);

/// Copy k of an instance set in its node's frame at `time`, as rendering uses it (in
/// single precision; scene/copies.hpp has the exact values): its rotation (spin, if
/// any, after the copy's own orientation) ...
Quat copy_rotation(const InstanceSet& set, std::size_t k, double time);
/// ... and its node_from_copy = T(position) · R · S(scale).
Mat4 node_from_copy(const InstanceSet& set, std::size_t k, double time);

}  // namespace quatray
