#include "scene/node_report.hpp"

#include "scene/copies.hpp"

namespace quatray {

RotationReport rotation_report(const Quat& q, const Mat3& m) {
  const AxisAngle aa = axis_angle(q);
  return {q, aa.axis, degrees_from_radians(aa.radians), m};
}

NodeReport node_report(const Scene& scene, const std::vector<PosedNode>& posed, int node) {
  const PosedNode& p = posed[node];
  return {scene.nodes[node].name, rotation_report(p.local_rotation, p.parent_from_local_rotation),
          rotation_report(p.world_rotation, rotation_matrix(p.world_rotation)),
          Vec3(p.world_from_local[3])};
}

NodeReport copy_report(const Scene& scene, const std::vector<PosedNode>& posed, int node,
                       std::size_t k, double time) {
  const Node& n = scene.nodes[node];
  const InstanceSet& set = scene.instance_sets[n.instance_set];
  const PosedNode& p = posed[node];
  // Exact, not as rendered: explain prints every number in full (spec: explain --json).
  const CopyPose copy = exact_copy(set, k);
  const Quat local = copy_rotation(set, copy, time);
  const Quat world = p.world_rotation * local;
  const Mat4 world_from_copy = p.world_from_local * node_from_copy(set, copy, time);
  return {n.name + "[" + std::to_string(k) + "]", rotation_report(local, rotation_matrix(local)),
          rotation_report(world, rotation_matrix(world)), Vec3(world_from_copy[3])};
}

Vec3 world_origin(const Scene& scene, const std::vector<PosedNode>& posed, NodeRef ref,
                  double time) {
  if (ref.copy < 0) return Vec3(posed[ref.node].world_from_local[3]);
  return copy_report(scene, posed, ref.node, static_cast<std::size_t>(ref.copy), time).position;
}

std::optional<CopyName> parse_copy_name(const std::string& name) {
  const std::size_t open = name.rfind('[');
  if (open == std::string::npos || name.back() != ']' || open + 2 >= name.size()) return {};
  std::size_t k = 0;
  for (std::size_t i = open + 1; i + 1 < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || k > 100000000) return {};
    k = 10 * k + static_cast<std::size_t>(name[i] - '0');
  }
  return CopyName{name.substr(0, open), k};
}

void for_each_report(const Scene& scene, const std::vector<PosedNode>& posed, double time,
                     const std::function<void(const NodeReport&)>& report) {
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const int node = static_cast<int>(i);
    report(node_report(scene, posed, node));
    if (scene.nodes[i].instance_set < 0) continue;
    const std::size_t copies = scene.instance_sets[scene.nodes[i].instance_set].size();
    for (std::size_t k = 0; k < copies; ++k) report(copy_report(scene, posed, node, k, time));
  }
}

}  // namespace quatray
