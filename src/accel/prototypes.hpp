#pragma once
// One Embree scene per shape prototype, built once and shared by all its instances.

#include <vector>

#include "accel/device.hpp"
#include "geometry/shape_geometry.hpp"

namespace quatray {

/// What shading needs of one geometry of a prototype (indexed by Embree's geomID).
struct PrototypePart {
  ShapePart::Kind kind = ShapePart::Kind::Triangles;
  std::vector<glm::uvec3> triangles;  ///< kept when there are vertex normals or rest positions
  /// Per vertex (empty: face normals); a deformable part with time steps has one set
  /// per step, step after step.
  std::vector<glm::vec3> normals;
  unsigned normal_steps = 1;
  /// Deformable parts: each vertex where the shape has it, so that a pattern sticks to a
  /// skin instead of sliding over it (empty: patterns use the hit point).
  std::vector<glm::vec3> rest_positions;
  std::optional<Color> fixed_color;
};

class Prototype {
 public:
  /// A `deformable` prototype keeps its vertex buffers writable (a skinned mesh): its
  /// BVH is refitted, not rebuilt, after each deform().
  Prototype(const Device& device, const ShapeGeometry& geometry, bool deformable = false);
  ~Prototype();
  Prototype(const Prototype&) = delete;
  Prototype& operator=(const Prototype&) = delete;

  RTCScene scene() const { return scene_; }
  const PrototypePart& part(unsigned geom_id) const { return parts_[geom_id]; }
  std::size_t triangle_count() const { return triangle_count_; }

  /// Deformable prototypes: Embree time steps over a shutter, each with its own vertex
  /// buffers (1: none). Allocates only when the count changes.
  void set_time_steps(unsigned steps);

  /// Deformable prototypes: calls write(part, positions, normals) for each triangle part,
  /// positions pointing into Embree's vertex buffer of time step `step` and normals into
  /// that step's shading normals (null when the part has none). Then recommit().
  template <typename Write>
  void deform(unsigned step, Write&& write) {
    for (unsigned g = 0; g < parts_.size(); ++g) {
      if (vertex_buffers_[g].empty()) continue;
      PrototypePart& p = parts_[g];
      write(g, vertex_buffers_[g][step],
            p.normals.empty() ? nullptr : p.normals.data() + step * p.rest_positions.size());
    }
  }
  /// After deform(): has Embree refit the prototype's BVH to the new vertices.
  void recommit();

  /// A deformable part's hit point at rest (u, v: Embree's barycentrics).
  glm::vec3 rest_point(unsigned geom_id, unsigned prim_id, float u, float v) const {
    const PrototypePart& p = parts_[geom_id];
    const glm::uvec3 t = p.triangles[prim_id];
    return (1.0f - u - v) * p.rest_positions[t.x] + u * p.rest_positions[t.y] +
           v * p.rest_positions[t.z];
  }

  /// The object-space shading normal at a hit (unnormalised), or Ng where the part has
  /// none; with time steps, blended between the two steps around the ray's `time`.
  glm::vec3 shading_normal(unsigned geom_id, unsigned prim_id, float u, float v,
                           const glm::vec3& geometric_normal, float time = 0.0f) const;

 private:
  RTCScene scene_ = nullptr;
  std::vector<PrototypePart> parts_;
  /// Per part, per time step; empty unless deformable triangles.
  std::vector<std::vector<glm::vec3*>> vertex_buffers_;
  unsigned time_steps_ = 1;
  std::size_t triangle_count_ = 0;
};

}  // namespace quatray
