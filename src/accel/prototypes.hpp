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
  std::vector<glm::vec3> normals;     ///< per vertex; empty: face normals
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
  Prototype(Prototype&& other) noexcept;
  Prototype(const Prototype&) = delete;
  Prototype& operator=(const Prototype&) = delete;
  Prototype& operator=(Prototype&&) = delete;

  RTCScene scene() const { return scene_; }
  const PrototypePart& part(unsigned geom_id) const { return parts_[geom_id]; }
  std::size_t triangle_count() const { return triangle_count_; }
  std::size_t part_count() const { return parts_.size(); }

  /// Deformable prototypes: calls write(part, positions, normals) for each triangle part,
  /// positions pointing into Embree's vertex buffer and normals into the shading normals
  /// (null when the part has none), then has Embree refit the prototype's BVH.
  template <typename Write>
  void deform(Write&& write) {
    for (unsigned g = 0; g < parts_.size(); ++g) {
      if (!vertex_buffers_[g]) continue;
      write(g, vertex_buffers_[g], parts_[g].normals.empty() ? nullptr : parts_[g].normals.data());
    }
    recommit();
  }

  /// A deformable part's hit point at rest (u, v: Embree's barycentrics).
  glm::vec3 rest_point(unsigned geom_id, unsigned prim_id, float u, float v) const {
    const PrototypePart& p = parts_[geom_id];
    const glm::uvec3 t = p.triangles[prim_id];
    return (1.0f - u - v) * p.rest_positions[t.x] + u * p.rest_positions[t.y] +
           v * p.rest_positions[t.z];
  }

  /// The object-space shading normal at a hit (unnormalised), or Ng where the part has none.
  glm::vec3 shading_normal(unsigned geom_id, unsigned prim_id, float u, float v,
                           const glm::vec3& geometric_normal) const;

 private:
  void recommit();

  RTCScene scene_ = nullptr;
  std::vector<PrototypePart> parts_;
  std::vector<glm::vec3*> vertex_buffers_;  ///< per part; null unless deformable triangles
  std::size_t triangle_count_ = 0;
};

}  // namespace quatray
