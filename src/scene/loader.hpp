#pragma once
// Loading a scene file (YAML or JSON, format 1) into the plain scene description.

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace quatray {

struct LoadOptions {
  /// Folders besides the scene's own that it may read files from (--allow-path); the
  /// environment's QUATRAY_ALLOW_PATHS adds more (scene/input_file.hpp).
  std::vector<std::string> allowed_folders;
};

/// Reads and checks a scene file. Throws SceneError (every message, in file order,
/// as FILE:LINE:COL: error: ...) when the file cannot be read or has any problem.
/// A glTF file (.gltf, .glb) instead of a scene gives a quick-look scene around it.
Scene load_scene(const std::string& path, const LoadOptions& options = {});

/// The same for text already in memory; `path` names it in messages and anchors
/// relative mesh paths.
Scene load_scene_text(std::string text, const std::string& path,
                      const LoadOptions& options = {});

}  // namespace quatray
