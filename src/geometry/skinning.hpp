#pragma once
// Skinning: a mesh's vertices moved by a weighted set of joint transforms, either
// linear blend skinning (LBS: Σ wᵢ Mᵢ applied to the vertex) or dual-quaternion
// skinning (DQS, Kavan, Collins, Žára and O'Sullivan 2007: each joint's rigid motion
// as a unit dual quaternion, sign-aligned with the vertex's first influence, blended,
// normalised, applied).
//
// Frames: a binding's rest vertices are in *bind space* (for a scene skin, the world at
// t = 0). Each joint brings bind space to the posed world: world_from_bind = J(t) · B,
// B the joint's inverse bind matrix (for a scene skin, J(0)⁻¹). The output is in the
// skinned node's own frame at that moment (local_from_world = the node's world
// transform inverted), so the node's instance transform puts it back in the world.
//
// A joint that is not rigid (scale, skew) is handled as Kavan et al. describe for
// DQS: M = R · U is split (Gram-Schmidt), U blended linearly and applied first, then
// the blended dual quaternion of the rigid parts (R, t).
//
// Normals are skinned with the vertices (LBS: the blended inverse transposes; DQS: the
// blended rotation), then normalised: no per-frame pass over the triangles.
//
// Depends on scene/ (Skin, chain weights); knows nothing about Embree. The per-frame
// work runs on all cores (TBB) and allocates nothing once a SkinPose has its size.

#include <cstdint>
#include <vector>

#include "geometry/shape_geometry.hpp"

namespace quatray {

/// One mesh bound to its joints: `influences` (joint, weight) pairs per vertex.
struct SkinBinding {
  int influences = 1;
  std::vector<std::uint16_t> joints;      ///< influences per vertex: indices into the skin's joints
  std::vector<float> weights;             ///< influences per vertex, summing to 1
  std::vector<glm::vec3> rest_positions;  ///< bind space
  std::vector<glm::vec3> rest_normals;    ///< bind space, unit; empty: face normals
  std::size_t size() const { return rest_positions.size(); }
};

/// A scene skin's binding of `mesh` (in its node's frame; world_from_mesh at t = 0)
/// to a chain of joints with these world origins at t = 0 (scene/skin_weights.hpp).
SkinBinding bind_to_chain(const TriangleMesh& mesh, const Mat4& world_from_mesh,
                          const std::vector<Vec3>& joint_origins, double blend);

/// A unit dual quaternion real + ε dual (float, GLM's quaternions).
struct DualQuat {
  glm::quat real{1, 0, 0, 0};
  glm::quat dual{0, 0, 0, 0};
};

/// The rigid motion p ↦ R p + t as a unit dual quaternion (R a rotation).
DualQuat dual_quat_of(const Quat& rotation, const Vec3& translation);

/// The joints' transforms at one moment, in the form the per-vertex loop wants.
struct SkinPose {
  SkinMethod method = SkinMethod::Linear;
  std::vector<glm::mat4x3> local_from_bind;  ///< LBS: local_from_world · world_from_bind
  std::vector<glm::mat3> normal_from_bind;   ///< LBS: inverse transpose of its linear part
  std::vector<DualQuat> rigid;               ///< DQS: the rigid part of world_from_bind
  std::vector<glm::mat3> stretch;            ///< DQS: U of M = R · U (identity when rigid)
  std::vector<glm::mat3> stretch_normals;    ///< DQS: U's inverse transpose
  bool stretched = false;                    ///< DQS: some joint is not rigid
  glm::mat4x3 local_from_world{1.0f};        ///< DQS: applied after the blend
  glm::mat3 local_normals_from_world{1.0f};  ///< DQS: its inverse transpose
};

/// Fills `pose` for `method` from each joint's world_from_bind and the skinned node's
/// world_from_local at that moment. Allocates only when the joint count grows.
void set_skin_pose(SkinPose& pose, SkinMethod method, const std::vector<Mat4>& world_from_bind,
                   const Mat4& world_from_local);

/// The binding's vertices (and, when both have them, normals) posed, in the node's
/// frame: written to positions[0, size) and normals[0, size) (normals may be null).
void skin_vertices(const SkinBinding& binding, const SkinPose& pose, glm::vec3* positions,
                   glm::vec3* normals);

}  // namespace quatray
