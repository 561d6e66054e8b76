#pragma once
// What `explain` reports about a node at a moment, and what a label's values show: its
// local and world rotation as a quaternion, an axis and angle and a matrix, and its
// world position. Kept in one place so that a label's {q(arm)} and explain's "world q"
// are the same numbers with the same sign. Depends on the posed scene only.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/pose.hpp"

namespace quatray {

/// One rotation in the forms explain prints.
struct RotationReport {
  Quat q{1, 0, 0, 0};  ///< as posed: never flipped to w ≥ 0 (q and −q show as they are)
  Vec3 axis{0, 0, 1};  ///< unit; +Z for the identity (math/rotation.hpp, axis_angle)
  double degrees = 0;  ///< 2·atan2(|v|, w), in [0, 360]
  Mat3 matrix{1.0};    ///< GLM layout (m[column][row]); acts on column vectors
};

/// A node, or one copy of a node with `scatter` or `instances`, at a moment.
struct NodeReport {
  std::string name;      ///< the node's name, or "<node name>[k]" for copy k
  RotationReport local;  ///< in the parent's frame (a copy: in its node's frame); its matrix is
                         ///< what turns the node, a shrunken one under matrix interpolation
  RotationReport world;  ///< matrix = rotation_matrix(q)
  Vec3 position{0.0};    ///< world origin
};

/// `q` with its axis, angle and the matrix `m`.
RotationReport rotation_report(const Quat& q, const Mat3& m);

/// scene.nodes[node] as posed in `posed` (the scene posed at some moment).
NodeReport node_report(const Scene& scene, const std::vector<PosedNode>& posed, int node);

/// Copy k of scene.nodes[node] (which has an instance set) at `time`, the moment `posed`
/// was posed at.
NodeReport copy_report(const Scene& scene, const std::vector<PosedNode>& posed, int node,
                       std::size_t k, double time);

/// The world origin of a node or of one of its copies at `time`, the moment `posed` was
/// posed at: the point `look_at` and `anchor` follow.
Vec3 world_origin(const Scene& scene, const std::vector<PosedNode>& posed, NodeRef ref,
                  double time);

/// A copy's name as reports write it, "NAME[k]", read back: NAME and k (at most 10^8);
/// nullopt for any other text.
struct CopyName {
  std::string node;
  std::size_t copy = 0;
};
std::optional<CopyName> parse_copy_name(const std::string& name);

/// Calls `report` for every node in scene order and, after a node with copies, for each
/// of its copies: the order explain prints them in.
void for_each_report(const Scene& scene, const std::vector<PosedNode>& posed, double time,
                     const std::function<void(const NodeReport&)>& report);

}  // namespace quatray
