// libFuzzer target: the scene loader (YAML and JSON text), then posing what loaded.
// A scene error is a fine answer; a crash, a hang, a leak or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/diagnostics.hpp"
#include "load/loader.hpp"
#include "scene/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  try {
    const quatray::Scene scene = quatray::load_scene_text(
        std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/fuzz.yaml");
    if (scene.nodes.size() < 100000) {  // posing is linear; keep each run quick
      quatray::pose(scene, 0.0);
      quatray::pose(scene, 1.25);
    }
  } catch (const quatray::SceneError&) {
  }
  return 0;
}
