#include "scene/pose.hpp"

#include "scene/copies.hpp"
#include "scene/moment.hpp"

namespace quatray {

PosedNode local_pose(const Scene& scene, const Node& node, double time) {
  PosedNode p;
  p.local_rotation = node.parent_from_local.rotation;
  p.parent_from_local_rotation = rotation_matrix(node.parent_from_local.rotation);
  p.local_translation = node.parent_from_local.translation;
  p.local_scale = node.parent_from_local.scale;
  if (node.motion < 0) return p;
  const NodeMotion& m = scene.motions[node.motion];
  if (m.expressions) {
    const Moment now(scene, time);
    const ExpressionChannels& e = *m.expressions;
    if (!e.rotate.empty()) {
      p.local_rotation = now.rotation(e.rotate);
      p.parent_from_local_rotation = rotation_matrix(p.local_rotation);
    }
    p.local_translation = now.vector(p.local_translation, e.translate);
    // A scale of 0 at this moment is allowed: the instance is not drawn (accel).
    p.local_scale = now.vector(p.local_scale, e.scale);
  }
  if (!m.rotation_keys.empty()) {
    const RotationSample r =
        sample_rotation(m.rotation_keys, time, m.interpolation, m.ease, m.shorter_arc);
    p.local_rotation = r.rotation;
    p.parent_from_local_rotation = r.matrix;
  }
  if (m.spin) {
    // About an axis of the parent frame, after the node's own rotation.
    const Quat turn = quat_from_axis_angle(m.spin->axis, m.spin->radians_per_second * time);
    p.local_rotation = turn * p.local_rotation;
    p.parent_from_local_rotation = rotation_matrix(turn) * p.parent_from_local_rotation;
  }
  if (!m.translation_keys.empty())
    p.local_translation = sample_vector(m.translation_keys, time, m.ease);
  if (!m.scale_keys.empty()) p.local_scale = sample_vector(m.scale_keys, time, m.ease);
  if (m.sampled_rotation) {
    p.local_rotation = sample_track_rotation(*m.sampled_rotation, time);
    p.parent_from_local_rotation = rotation_matrix(p.local_rotation);
  }
  if (m.sampled_translation)
    p.local_translation = sample_track_vector(*m.sampled_translation, time);
  if (m.sampled_scale) p.local_scale = sample_track_vector(*m.sampled_scale, time);
  return p;
}

namespace {
Mat4 parent_from_local(const PosedNode& p) {
  const Mat3 s(Vec3(p.local_scale.x, 0, 0), Vec3(0, p.local_scale.y, 0),
               Vec3(0, 0, p.local_scale.z));
  Mat4 m(p.parent_from_local_rotation * s);
  m[3] = glm::dvec4(p.local_translation, 1.0);
  return m;
}
}  // namespace

std::vector<PosedNode> pose(const Scene& scene, double time) {
  std::vector<PosedNode> posed;
  posed.reserve(scene.nodes.size());
  for (const Node& node : scene.nodes) {
    PosedNode p = local_pose(scene, node, time);
    const Mat4 local = parent_from_local(p);
    if (node.parent < 0) {
      p.world_rotation = p.local_rotation;
      p.world_from_local = local;
    } else {
      const PosedNode& parent = posed[node.parent];  // parents come first
      p.world_rotation = parent.world_rotation * p.local_rotation;
      p.world_from_local = parent.world_from_local * local;
    }
    posed.push_back(p);
  }
  return posed;
}

Quat copy_rotation(const InstanceSet& set, std::size_t k, double time) {
  return copy_rotation(set, rendered_copy(set, k), time);
}

Mat4 node_from_copy(const InstanceSet& set, std::size_t k, double time) {
  return node_from_copy(set, rendered_copy(set, k), time);
}

}  // namespace quatray
