#pragma once
// The geometry of a shape prototype in its own object space: triangle meshes with
// optional per-vertex normals, and analytic spheres where Embree has them.
//
// Depends on scene/ (ShapeDesc, SceneError) only; knows nothing about Embree.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  ///< per vertex, or empty: shade with face normals
  std::vector<glm::uvec3> triangles;
};

/// One piece of a prototype; the axes shape, for one, has three arrows of fixed colours.
struct ShapePart {
  enum class Kind { Triangles, Sphere };
  Kind kind = Kind::Triangles;
  TriangleMesh mesh;                 ///< Triangles
  float sphere_radius = 1.0f;        ///< Sphere, centred at the origin
  std::optional<Color> fixed_color;  ///< overrides the material's colour
  /// A glTF skinned mesh's influences per vertex (JOINTS_n/WEIGHTS_n, weights summing
  /// to 1); influences 0: none.
  int influences = 0;
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
};

struct ShapeGeometry {
  std::vector<ShapePart> parts;
};

/// A shape file could not be read; the message names the file and the problem. `file`
/// and `problem` hold the two parts apart when the problem is about the file as a
/// whole (a glTF file: a quick look at it reports "FILE: error: PROBLEM").
struct GeometryError : std::runtime_error {
  using std::runtime_error::runtime_error;
  GeometryError(std::string file_, std::string problem_)
      : std::runtime_error(file_ + ": " + problem_),
        file(std::move(file_)),
        problem(std::move(problem_)) {}
  std::string file, problem;  ///< empty unless made from the two
};

/// Builds (tessellates, or loads from its file) the geometry of a prototype.
ShapeGeometry build_shape(const ShapeDesc& shape);

/// How build_scene_shape treats the analytic sphere: Embree's primitive (rendering), or
/// triangles (export, which writes nothing but triangles).
enum class SphereAs { Primitive, Mesh };

/// Builds scene.shapes[index] as build_shape does, with each Sphere part made a mesh by
/// sphere_mesh (the shape's `segments`, default 64 x 32) when asked. Throws SceneError
/// at the shape (or where its file is named) when its geometry cannot be built.
ShapeGeometry build_scene_shape(const Scene& scene, int index,
                                SphereAs spheres = SphereAs::Primitive);

/// The default tessellation of a sphere made a mesh: around x across.
constexpr int kSphereMeshAround = 64;
constexpr int kSphereMeshAcross = 32;

/// A UV sphere of `radius` about the origin, pole to pole along +Y: `across` bands of
/// latitude, each `around` quads (a triangle at each pole), smooth normals, a seam of
/// duplicated vertices at phi = 0 as the other surfaces of revolution have
/// ((across + 1) x (around + 1) vertices, 2 · around · (across − 1) triangles).
TriangleMesh sphere_mesh(float radius, int around, int across);

/// A mesh file's bytes, read with read_input_file's checks (load/input_file.hpp); throws
/// as bad_mesh does.
std::string read_mesh_file(const std::string& path);
/// Throws GeometryError "cannot read mesh PATH: WHY".
[[noreturn]] void bad_mesh(const std::string& path, const std::string& why);

/// Reads a Wavefront OBJ file into one triangle mesh (polygons are triangulated).
TriangleMesh load_obj(const std::string& path);
/// Reads a PLY file (ASCII or binary): vertices x, y, z (and nx, ny, nz when every
/// vertex has a usable one), faces' vertex_indices as fans (ply_stl.cpp).
TriangleMesh load_ply(const std::string& path);
/// Reads an STL file (ASCII or binary); faces shade flat (ply_stl.cpp).
TriangleMesh load_stl(const std::string& path);
/// The triangles of a glTF file's meshes[mesh] in its own space, one part per primitive
/// (coloured by its material's base colour), with its skin influences when `skinned`;
/// mesh -1: every mesh of the file's scene, placed where its nodes put it at rest
/// (gltf_mesh.cpp).
ShapeGeometry load_gltf(const std::string& path, int mesh, bool skinned = false);

}  // namespace quatray
