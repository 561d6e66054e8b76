#include "arrays.hpp"

#include <cstring>

#include "image/image_file.hpp"

namespace quatray::python {

namespace py = pybind11;

namespace {

/// An array over `values`, which it keeps alive (moved onto the heap, freed with it).
template <typename T>
py::array owning_array(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), owner);
}

}  // namespace

py::array rgba8_array(const Image& image, bool alpha) {
  const std::size_t pixels = image.pixels.size();
  std::vector<unsigned char> rgba;
  if (alpha) {
    rgba = encode_srgb8(image, 4);
  } else {
    // The PNG's three channels, then opaque: encoding four would unassociate the colour.
    const std::vector<unsigned char> rgb = encode_srgb8(image, 3);
    rgba.resize(pixels * 4);
    for (std::size_t i = 0; i < pixels; ++i) {
      std::memcpy(&rgba[i * 4], &rgb[i * 3], 3);
      rgba[i * 4 + 3] = 255;
    }
  }
  return owning_array(std::move(rgba), {image.height, image.width, 4});
}

py::array linear_array(Image&& image, bool alpha) {
  const std::size_t pixels = image.pixels.size();
  const int channels = alpha ? 4 : 3;
  std::vector<float> values(pixels * channels);
  for (std::size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < channels; ++c) values[i * channels + c] = image.pixels[i][c];
  image.pixels.clear();
  image.pixels.shrink_to_fit();
  return owning_array(std::move(values), {image.height, image.width, channels});
}

MeshArrays mesh_arrays(const WorldMesh& mesh) {
  MeshArrays out;
  out.vertices.reserve(mesh.vertex_count() * 3);
  out.triangles.reserve(mesh.triangle_count() * 3);
  std::int64_t first = 0;  // the instance's first vertex, counting those before it
  mesh.for_each_instance([&](const WorldInstance& instance) {
    const std::size_t vertices = instance.mesh->positions.size();
    for (std::size_t v = 0; v < vertices; ++v) {
      const glm::vec3 p = instance.position(v);
      out.vertices.insert(out.vertices.end(), {double(p.x), double(p.y), double(p.z)});
    }
    for (std::size_t f = 0; f < instance.mesh->triangles.size(); ++f) {
      const glm::uvec3 t = instance.triangle(f);
      out.triangles.insert(out.triangles.end(), {first + t.x, first + t.y, first + t.z});
    }
    first += static_cast<std::int64_t>(vertices);
  });
  return out;
}

py::tuple mesh_tuple(MeshArrays&& arrays) {
  const auto n = static_cast<py::ssize_t>(arrays.vertices.size() / 3);
  const auto m = static_cast<py::ssize_t>(arrays.triangles.size() / 3);
  return py::make_tuple(owning_array(std::move(arrays.vertices), {n, 3}),
                        owning_array(std::move(arrays.triangles), {m, 3}));
}

}  // namespace quatray::python
