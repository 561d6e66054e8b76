#include "accel/prototypes.hpp"

#include <algorithm>
#include <cstring>

namespace quatray {

namespace {

RTCGeometry triangle_geometry(RTCDevice device, const TriangleMesh& mesh) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree allocates (and pads) its own buffers; our copy can then be dropped.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles.size()));
  if (vertices)
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
  if (indices)
    std::memcpy(indices, mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
  return g;
}

RTCGeometry sphere_geometry(RTCDevice device, float radius) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  if (point) {
    point[0] = point[1] = point[2] = 0.0f;
    point[3] = radius;
  }
  return g;
}

}  // namespace

Prototype::Prototype(const Device& device, const ShapeGeometry& geometry, bool deformable) {
  scene_ = rtcNewScene(device.handle());
  rtcSetSceneBuildQuality(scene_, deformable ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
  if (deformable) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC);
  for (const ShapePart& part : geometry.parts) {
    const bool triangles = part.kind == ShapePart::Kind::Triangles;
    RTCGeometry g = triangles ? triangle_geometry(device.handle(), part.mesh)
                              : sphere_geometry(device.handle(), part.sphere_radius);
    glm::vec3* writable = nullptr;
    if (deformable && triangles) {
      // Refit keeps the BVH's topology and moves its boxes: the triangles stay the same.
      rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
      writable = static_cast<glm::vec3*>(rtcGetGeometryBufferData(g, RTC_BUFFER_TYPE_VERTEX, 0));
    }
    vertex_buffers_.emplace_back();
    if (writable) vertex_buffers_.back().push_back(writable);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);  // ids count up from 0, matching parts_
    rtcReleaseGeometry(g);
    PrototypePart info;
    info.kind = part.kind;
    info.fixed_color = part.fixed_color;
    if (triangles && (deformable || !part.mesh.normals.empty())) {
      info.triangles = part.mesh.triangles;
      info.normals = part.mesh.normals;
    }
    if (writable) info.rest_positions = part.mesh.positions;
    triangle_count_ += part.mesh.triangles.size();
    parts_.push_back(std::move(info));
  }
  try {
    commit_or_stop(scene_);
    device.check("build a prototype");
  } catch (...) {
    // A stop request or a device error: the destructor will not run for a throwing constructor.
    rtcReleaseScene(scene_);
    scene_ = nullptr;
    throw;
  }
}

Prototype::~Prototype() {
  if (scene_) rtcReleaseScene(scene_);
}

void Prototype::set_time_steps(unsigned steps) {
  if (steps == time_steps_) return;
  for (unsigned g = 0; g < parts_.size(); ++g) {
    if (vertex_buffers_[g].empty()) continue;
    PrototypePart& p = parts_[g];
    const std::size_t n = p.rest_positions.size();
    RTCGeometry geometry = rtcGetGeometry(scene_, g);
    rtcSetGeometryTimeStepCount(geometry, steps);
    // Embree keeps the buffers of the steps it still has; each slot is set anew anyway,
    // since the caller writes every step before the next commit.
    vertex_buffers_[g].resize(steps);
    for (unsigned k = 0; k < steps; ++k)
      vertex_buffers_[g][k] = static_cast<glm::vec3*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT3, 3 * sizeof(float), n));
    if (!p.normals.empty()) p.normals.resize(n * steps);
    p.normal_steps = steps;
  }
  time_steps_ = steps;
}

void Prototype::recommit() {
  for (unsigned g = 0; g < parts_.size(); ++g) {
    if (vertex_buffers_[g].empty()) continue;
    RTCGeometry geometry = rtcGetGeometry(scene_, g);
    // Embree reads a buffer again only when told it changed, and the geometry and
    // then its scene must be committed, or rays meet the old triangles.
    for (unsigned k = 0; k < time_steps_; ++k)
      rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, k);
    rtcCommitGeometry(geometry);
  }
  commit_or_stop(scene_);
}

glm::vec3 Prototype::shading_normal(unsigned geom_id, unsigned prim_id, float u, float v,
                                    const glm::vec3& geometric_normal, float time) const {
  const PrototypePart& p = parts_[geom_id];
  if (p.normals.empty()) return geometric_normal;
  const glm::uvec3 t = p.triangles[prim_id];
  const auto at = [&](std::size_t step) {
    const glm::vec3* n = p.normals.data() + step * p.rest_positions.size();
    return (1.0f - u - v) * n[t.x] + u * n[t.y] + v * n[t.z];
  };
  if (p.normal_steps == 1) return at(0);
  // Embree interpolates the vertices linearly between steps: the normals likewise.
  const float f = std::clamp(time, 0.0f, 1.0f) * float(p.normal_steps - 1);
  const std::size_t k = std::min<std::size_t>(std::size_t(f), p.normal_steps - 2);
  const float along = f - float(k);
  return (1.0f - along) * at(k) + along * at(k + 1);
}

}  // namespace quatray
