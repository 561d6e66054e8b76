#pragma once
// The one layout of a located message, "FILE:LINE:COL: KIND: TEXT", shared by
// Diagnostics (the loader's errors, sorted) and the messages made one at a time after
// loading (a transform out of range, a label not drawn, a shape that cannot be built).

#include <string>

#include "scene/source_loc.hpp"

namespace quatray {

struct Scene;

/// "FILE:LINE:COL: KIND: TEXT", or "FILE: KIND: TEXT" for line 0 (a file without lines
/// to name). `kind`: "error", "warning" or "note".
std::string located(const std::string& file, SourceLoc loc, const char* kind,
                    const std::string& text);

/// A warning at `loc` in the scene file (the scene still renders): "FILE:LINE:COL:
/// warning: message" ("FILE: warning: ..." for a quick look at a model).
std::string scene_warning_at(const Scene& scene, SourceLoc loc, const std::string& message);

}  // namespace quatray
