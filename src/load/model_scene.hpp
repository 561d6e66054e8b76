#pragma once
// A glTF model given where a scene is expected: a quick-look scene around it.

#include <string>

#include "scene/scene.hpp"

namespace quatray {

/// A scene importing the glTF file at `path`, with a camera framing its rest-pose
/// bounds, lights, a floor under it, and (when it has animations) an animation block
/// as long as they are. Throws SceneError (glTF errors included).
Scene load_model_file(const std::string& path);

}  // namespace quatray
