#include "cli/animation_plan.hpp"

#include <filesystem>

#include "cli/render_setup.hpp"

namespace quatray {

namespace {

bool is_gif(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".gif" || ext == ".GIF";
}

bool has_placeholder(const std::string& pattern) {
  return pattern.find('#') != std::string::npos || pattern.find('%') != std::string::npos;
}

FrameRange whole_range(const Scene& scene, const Options& o, AnimationPlan& plan) {
  const double duration = o.duration.value_or(scene.animation.duration);
  if (duration > 0) plan.count = frame_count(duration, plan.fps);
  if (!o.frames.empty()) {
    auto range = parse_frame_range(o.frames);
    if (!range)
      throw UsageError{"--frames must be A-B or A (whole numbers, A <= B), got \"" + o.frames +
                       "\""};
    return *range;
  }
  if (plan.count == 0)
    throw UsageError{
        "the scene has no animation block with a duration: give --duration or --frames"};
  return {0, plan.count - 1};
}

}  // namespace

AnimationPlan plan_animation(const Scene& scene, const Options& o) {
  AnimationPlan plan;
  plan.fps = fps_for(scene, o);
  const FrameRange range = whole_range(scene, o, plan);
  if (!o.shard.empty()) {
    auto s = parse_shard(o.shard);
    if (!s) throw UsageError{"--shard must be I/N with 0 <= I < N, got \"" + o.shard + "\""};
    plan.shard = *s;
  }
  plan.frames = frames_to_render(range, plan.shard);
  plan.pattern_text = o.output;
  if (plan.pattern_text.empty()) plan.pattern_text = scene.output.frames;
  if (plan.pattern_text.empty()) plan.pattern_text = "out/" + scene.name + "/frame_####.png";
  plan.gif = o.gif;
  if (is_gif(plan.pattern_text) && !has_placeholder(plan.pattern_text)) {
    plan.gif = plan.pattern_text;  // one animated GIF and no frame files
    return plan;
  }
  std::string error;
  plan.pattern = FramePattern::parse(plan.pattern_text, &error);
  if (!plan.pattern) throw UsageError{error};
  return plan;
}

std::string beside_frames(const Scene& scene, const AnimationPlan& plan,
                          const std::string& extension) {
  const std::filesystem::path folder = std::filesystem::path(plan.pattern_text).parent_path();
  return (folder / (scene.name + extension)).string();
}

}  // namespace quatray
