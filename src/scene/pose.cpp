#include "scene/pose.hpp"

namespace quatray {

std::vector<PosedNode> pose(const Scene& scene, double /*time: nodes are static so far*/) {
  std::vector<PosedNode> posed(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    PosedNode& p = posed[i];
    p.local = node.local;
    const Mat4 parent_from_local = matrix_from_trs(node.local);
    if (node.parent < 0) {
      p.world_rotation = node.local.rotation;
      p.world_from_local = parent_from_local;
    } else {
      const PosedNode& parent = posed[node.parent];  // parents come first
      p.world_rotation = parent.world_rotation * node.local.rotation;
      p.world_from_local = parent.world_from_local * parent_from_local;
    }
  }
  return posed;
}

}  // namespace quatray
