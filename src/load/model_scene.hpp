#pragma once
// A glTF model given where a scene is expected: a quick-look scene around it.

#include <string>

#include "load/loader.hpp"
#include "scene/scene.hpp"

namespace quatray {

/// A scene importing the glTF file at `path`, with a camera framing the bounds its
/// meshes reach over the animation played (skins posed), lights, a floor under it, and (when it has
/// animations) the one named `animation` playing (default: the file's first, as glTF viewers do),
/// with an animation block as long as it is. Throws SceneError (glTF errors included, and an
/// animation name the file lacks). Warnings go to `warn` (empty: stderr).
Scene load_model_file(const std::string& path, const std::string& animation = "",
                      const WarningSink& warn = {});

}  // namespace quatray
