// PLY and STL meshes through Open Asset Import Library (Debian's libassimp-dev): a
// well-kept reader of both formats (ASCII and binary PLY of any endianness, ASCII
// and binary STL) that we need not write ourselves. OBJ stays with tinyobjloader and
// glTF with tinygltf, whose data quatray reads directly.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>

#include "geometry/shape_geometry.hpp"

namespace quatray {

TriangleMesh load_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // Triangulate polygons. No ValidateDataStructure: it rejects a whole file for one
  // empty part (an STL with an empty solid); faces are checked against the vertices
  // below instead, so nothing reads out of bounds.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode)
    throw GeometryError("cannot read mesh " + path + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  // STL stores one normal per face (often zero, from careless exporters): the face's own
  // geometric normal is as good and always right. PLY's vertex normals shade smoothly.
  const std::string ext = std::filesystem::path(path).extension().string();
  bool all_normals = ext != ".stl" && ext != ".STL";
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) all_normals &= scene->mMeshes[m]->HasNormals();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      if (all_normals) {
        const aiVector3D& n = part->mNormals[v];
        const glm::vec3 normal(n.x, n.y, n.z);
        const float length = glm::length(normal);
        if (!(length > 0) || !std::isfinite(length)) all_normals = false;  // unusable: drop all
        mesh.normals.push_back(normal / length);
      }
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no surface
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= part->mNumVertices)
          throw GeometryError("cannot read mesh " + path + ": a face refers to vertex " +
                              std::to_string(face.mIndices[k]) + " of " +
                              std::to_string(part->mNumVertices));
      mesh.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                  base + face.mIndices[2]);
    }
  }
  if (mesh.triangles.empty()) throw GeometryError("mesh " + path + " has no triangles");
  if (!all_normals) mesh.normals.clear();
  return mesh;
}

}  // namespace quatray
