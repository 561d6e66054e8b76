// libFuzzer target: glTF files, both ways quatray reads them: imported into a scene
// (nodes, TRS, animations, posed at a few moments) and as mesh geometry.
#include <cstddef>
#include <cstdint>

#include "fuzz_files.hpp"
#include "geometry/shape_geometry.hpp"
#include "scene/diagnostics.hpp"
#include "load/gltf_document.hpp"
#include "load/loader.hpp"
#include "scene/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The first byte picks .gltf (JSON) or .glb (binary container).
  if (size < 1) return 0;
  const std::string path =
      quatray::fuzz::write_input(data + 1, size - 1, data[0] & 1 ? ".glb" : ".gltf");
  try {
    const quatray::Scene scene = quatray::load_scene_text(
        "camera: {}\nnodes: [{name: m, import: \"" + path + "\"}]\n", "/dev/shm/fuzz.yaml");
    for (double t : {0.0, 0.37, 1.0, 9.0}) quatray::pose(scene, t);
  } catch (const quatray::SceneError&) {
  }
  try {
    quatray::load_gltf(path, -1);
  } catch (const quatray::GeometryError&) {
  }
  return 0;
}
