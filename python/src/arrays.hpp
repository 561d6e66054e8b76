#pragma once
// Rendered images and world meshes as NumPy arrays, handed over without a copy where
// the data already has the array's layout (the vector is moved into the array's owner).

#include <pybind11/numpy.h>

#include "geometry/world_mesh.hpp"
#include "render/image.hpp"

namespace quatray::python {

/// (H, W, 4) uint8: the values `quatray render` writes to a PNG (sRGB; with `alpha` the
/// colour unassociated and A the coverage, else A = 255).
pybind11::array rgba8_array(const Image& image, bool alpha);

/// (H, W, 4) float32 linear RGBA with `alpha` (colour premultiplied, as EXR holds it),
/// else (H, W, 3) linear RGB.
pybind11::array linear_array(Image&& image, bool alpha);

/// What `quatray export` writes, as arrays: float64 (N, 3) world positions (the floats the
/// PLY holds) and int64 (M, 3) vertex indices, instances in explain order.
struct MeshArrays {
  std::vector<double> vertices;
  std::vector<std::int64_t> triangles;
};
MeshArrays mesh_arrays(const WorldMesh& mesh);
pybind11::tuple mesh_tuple(MeshArrays&& arrays);

}  // namespace quatray::python
