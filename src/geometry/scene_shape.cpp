// A scene's shape built for a consumer (the renderer's prototypes, the mesh export),
// with the geometry's own failures turned into scene errors at the shape.
#include <cstdio>

#include "geometry/shape_geometry.hpp"
#include "scene/diagnostics.hpp"
#include "scene/located.hpp"
#include "scene/machine.hpp"

namespace quatray {

namespace {

/// "FILE:LINE:COL: error: MESSAGE" at `at` in the file that defines the shape (the scene
/// file, or an included one).
SceneError error_in_shape(const Scene& scene, const ShapeDesc& shape, SourceLoc at,
                          const std::string& message) {
  const std::string& file = shape.defined_in.empty() ? scene.source_path : shape.defined_in;
  return SceneError{{located(file, at, "error", message)}};
}

SceneError error_at_shape(const Scene& scene, const ShapeDesc& shape, const GeometryError& e) {
  if (scene.quick_look) {  // no scene file of the user's to point into
    if (e.file.empty()) return SceneError{{located(shape.file, SourceLoc{}, "error", e.what())}};
    return SceneError{{located(e.file, SourceLoc{}, "error", e.problem)}};
  }
  return error_in_shape(scene, shape, shape.file_loc.line ? shape.file_loc : shape.loc,
                        e.what() + std::string(" (shape \"") + shape.name + "\")");
}

void mesh_spheres(const Scene& scene, ShapeGeometry& g, const ShapeDesc& shape) {
  if (shape.type != ShapeType::Sphere) return;
  const int around = shape.segments[0] > 0 ? shape.segments[0] : kSphereMeshAround;
  const int across = shape.segments[1] > 0 ? shape.segments[1] : kSphereMeshAcross;
  // The loader budgets the tessellations rendering makes, and renders no sphere as a
  // mesh: at 4096 x 4096 one is some 800 MB (a position and a normal per vertex, three
  // indices per triangle).
  const double bytes = (around + 1.0) * (across + 1.0) * 24 + 2.0 * around * across * 12;
  if (bytes > spare_memory()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  " makes a mesh of about %.1f GiB, more than this machine can spare (%.1f GiB): "
                  "use fewer segments",
                  bytes / 1073741824.0, spare_memory() / 1073741824.0);
    throw error_in_shape(scene, shape, shape.segments_loc.line ? shape.segments_loc : shape.loc,
                         "\"segments\" in shape \"" + shape.name + "\"" + text);
  }
  for (ShapePart& part : g.parts) {
    if (part.kind != ShapePart::Kind::Sphere) continue;
    part.kind = ShapePart::Kind::Triangles;
    part.mesh = sphere_mesh(part.sphere_radius, around, across);
  }
}

}  // namespace

ShapeGeometry build_scene_shape(const Scene& scene, int index, SphereAs spheres) {
  const ShapeDesc& shape = scene.shapes[index];
  try {
    ShapeGeometry g = build_shape(shape);
    if (spheres == SphereAs::Mesh) mesh_spheres(scene, g, shape);
    return g;
  } catch (const GeometryError& e) {
    throw error_at_shape(scene, shape, e);
  }
}

}  // namespace quatray
