#pragma once
// A WorldMesh as the bytes of one PLY or OBJ file, streamed: they go to a sink a
// buffer (1 MiB) at a time, so memory stays flat however many instances there are.
//
//  - PLY: `format binary_little_endian 1.0`; `element vertex V` with `property float
//    x`, `y`, `z`; `element face F` with `property list uchar int vertex_indices`,
//    three each. The vertices of every instance come first, then the faces.
//  - OBJ: per instance an `o NAME` line, its `v x y z` lines (%.9g, which reads back
//    as the very float the PLY holds), then its `f a b c` lines (1-based, counting the
//    vertices of the instances before it).
//
// Positions and faces only (no normals, texture coordinates or materials); every
// face is counter-clockwise seen from outside. Writes no file itself (the command
// line owns the file, its temporary name and the rename).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "geometry/world_mesh.hpp"

namespace quatray {

enum class MeshFormat { Ply, Obj };

/// The format a file name asks for by its extension (.ply, .obj, any case), or none.
std::optional<MeshFormat> mesh_format_of(const std::string& path);

/// PLY's indices are 32-bit signed ints: more vertices than this need OBJ.
constexpr std::uint64_t kMaxPlyVertices = 2147483647;

/// Where the bytes go; throws to stop the writing.
using ByteSink = std::function<void(const char* data, std::size_t size)>;

/// The size of the file write_mesh makes: exact for PLY, the least it can be for OBJ
/// (whose numbers vary in length).
std::uint64_t minimum_file_bytes(const WorldMesh& mesh, MeshFormat format,
                                 const std::string& comment);

/// Writes `mesh` in `format`; `comment` (one line; control characters become spaces)
/// goes into the header. Throws what the sink or the mesh throws (Interrupted,
/// SceneError).
void write_mesh(const WorldMesh& mesh, MeshFormat format, const std::string& comment,
                const ByteSink& sink);

}  // namespace quatray
