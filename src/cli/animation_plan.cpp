#include "cli/animation_plan.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>

#include "cli/render_setup.hpp"
#include "scene/diagnostics.hpp"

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
  if (duration > 0) {
    const std::optional<int> count = frame_count(duration, plan.fps);
    if (!count) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "%g s at %g fps is more frames than quatray counts (at most %d): give a "
                    "shorter --duration or a lower --fps",
                    duration, plan.fps, std::numeric_limits<int>::max());
      throw UsageError{text};
    }
    plan.count = *count;
  }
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

std::optional<int> frame_named(const FramePattern& pattern, const std::string& path) {
  namespace fs = std::filesystem;
  if (auto f = pattern.frame_of(path)) return f;
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(fs::absolute(path), ec).string();
  if (ec) return std::nullopt;
  return pattern.canonical().frame_of(canonical);
}

AnimationPlan plan_animation(const Scene& scene, const Options& o) {
  AnimationPlan plan;
  plan.fps = fps_for(scene, o);
  const FrameRange range = whole_range(scene, o, plan);
  if (!o.shard.empty()) {
    auto s = parse_shard(o.shard);
    if (!s) throw UsageError{"--shard must be I/N with 0 <= I < N, got \"" + o.shard + "\""};
    plan.shard = *s;
  }
  plan.frames = FrameList(range, plan.shard);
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
  if (!plan.pattern) {
    if (!o.output.empty()) throw UsageError{"-o: " + error};
    throw scene_error_at(scene, scene.output.frames_loc, "\"frames\" in output: " + error);
  }
  // Written last, the GIF would replace a frame (or be replaced by one).
  if (!plan.gif.empty() && frame_named(*plan.pattern, plan.gif))
    throw UsageError{"--gif " + plan.gif + " is one of the frame files (" + plan.pattern_text +
                     "); refusing to overwrite it"};
  return plan;
}

std::string beside_frames(const Scene& scene, const AnimationPlan& plan,
                          const std::string& extension) {
  const std::filesystem::path folder = std::filesystem::path(plan.pattern_text).parent_path();
  return (folder / (scene.name + extension)).string();
}

}  // namespace quatray
