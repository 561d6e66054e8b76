// libFuzzer target: mesh files through quatray's mesh shape (OBJ by tinyobjloader,
// PLY and STL by assimp), with every index checked by quatray.
#include <cstddef>
#include <cstdint>

#include "fuzz_files.hpp"
#include "geometry/shape_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl"};
  quatray::ShapeDesc shape;
  shape.type = quatray::ShapeType::Mesh;
  shape.file = quatray::fuzz::write_input(data + 1, size - 1, kExtensions[data[0] % 3]);
  try {
    quatray::build_shape(shape);
  } catch (const quatray::GeometryError&) {
  }
  return 0;
}
