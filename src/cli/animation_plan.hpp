#pragma once
// What an animation run works on, from the scene and the command line: the frame
// rate, the frames (after --frames and --shard), the file each frame goes to and the
// GIF. Shared by `animate`, which renders the frames, and `assemble`, which checks
// them and makes the GIF and MP4 from files other runs (a render farm) wrote.

#include <optional>
#include <string>
#include <vector>

#include "cli/frame_plan.hpp"
#include "cli/options.hpp"
#include "scene/scene.hpp"

namespace quatray {

struct AnimationPlan {
  double fps = 24;
  int count = 0;                        ///< frames in the whole animation (0: unknown)
  FrameList frames;                     ///< the ones this run works on
  Shard shard;                          ///< --shard (1 of 1 without it)
  std::string pattern_text;             ///< the frame pattern as given
  std::optional<FramePattern> pattern;  ///< none: only a GIF
  std::string gif;                      ///< --gif, or -o when it names one GIF
};

/// Throws UsageError for a bad --frames, --shard or frame pattern (SceneError, at the
/// key, for a bad output.frames), when the scene has no duration and --frames does not
/// say which frames, or when the GIF would be one of the frame files.
AnimationPlan plan_animation(const Scene& scene, const Options& options);

/// The frame of `pattern` whose file `path` is (as written or made canonical), if any.
std::optional<int> frame_named(const FramePattern& pattern, const std::string& path);

/// Where assembled files go by default: beside the frames, named after the scene
/// ("out/spin/frame_####.png" → "out/spin/spin.gif" for extension ".gif").
std::string beside_frames(const Scene& scene, const AnimationPlan& plan,
                          const std::string& extension);

}  // namespace quatray
