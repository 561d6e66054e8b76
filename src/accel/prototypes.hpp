#pragma once
// One Embree scene per shape prototype, built once and shared by all its instances.

#include <vector>

#include "accel/device.hpp"
#include "geometry/shape_geometry.hpp"

namespace quatray {

/// What shading needs of one geometry of a prototype (indexed by Embree's geomID).
struct PrototypePart {
  ShapePart::Kind kind = ShapePart::Kind::Triangles;
  std::vector<glm::uvec3> triangles;  ///< kept only when there are vertex normals
  std::vector<glm::vec3> normals;     ///< per vertex; empty: face normals
  std::optional<Color> fixed_color;
};

class Prototype {
 public:
  Prototype(const Device& device, const ShapeGeometry& geometry);
  ~Prototype();
  Prototype(Prototype&& other) noexcept;
  Prototype(const Prototype&) = delete;
  Prototype& operator=(const Prototype&) = delete;
  Prototype& operator=(Prototype&&) = delete;

  RTCScene scene() const { return scene_; }
  const PrototypePart& part(unsigned geom_id) const { return parts_[geom_id]; }
  std::size_t triangle_count() const { return triangle_count_; }

  /// The object-space shading normal at a hit (unnormalised), or Ng where the part has none.
  glm::vec3 shading_normal(unsigned geom_id, unsigned prim_id, float u, float v,
                           const glm::vec3& geometric_normal) const;

 private:
  RTCScene scene_ = nullptr;
  std::vector<PrototypePart> parts_;
  std::size_t triangle_count_ = 0;
};

}  // namespace quatray
