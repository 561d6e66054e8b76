#pragma once
#include <string>

namespace quatray::bench {

/// bench --model FILE [FRAMES]: a skinned model's animation (a glTF file as the quick
/// look shows it, or a scene), frame by frame as `animate` does: posing, skinning
/// (deform, refit, re-commit) and tracing 1280x720 at 1 spp, medians and frames/s.
int run_model(const std::string& path, int frames);

}  // namespace quatray::bench
