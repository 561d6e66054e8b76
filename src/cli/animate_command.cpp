// quatray animate: every frame of an animation, written while the next renders.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include "accel/instances.hpp"
#include "cli/animation_plan.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "cli/render_setup.hpp"
#include "image/frame_writer.hpp"
#include "load/loader.hpp"
#include "overlay/labels.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"
#include "scene/moment.hpp"

namespace quatray {

namespace {

struct Timings {
  double pose = 0, trace = 0;
  RayCounts rays;
  int rendered = 0, skipped = 0;
};

void print_summary(const AnimationPlan& plan, const Timings& t, double writing, double total) {
  const double rate = t.trace > 0 ? t.rays.total() / t.trace : 0;
  std::fprintf(stderr,
               "quatray: %zu frames (%d rendered, %d kept) in %.2f s, %.2f frames/s, %srays/s; "
               "time: update %.0f%%, trace %.0f%%, write %.0f%% (on its own thread)\n",
               plan.frames.size(), t.rendered, t.skipped, total, t.rendered / std::max(total, 1e-9),
               mega(rate).c_str(), 100 * t.pose / std::max(total, 1e-9),
               100 * t.trace / std::max(total, 1e-9), 100 * writing / std::max(total, 1e-9));
}

/// Expressions are evaluated at every frame first, so that a value that is not finite at
/// some frame stops the run before any frame is written (when the frames are few enough
/// for that to take a moment: a moment costs microseconds, bench --moment).
void check_moments(const Scene& scene, const AnimationPlan& plan, bool labels) {
  constexpr std::size_t kMaxChecked = 100000;
  const bool values =
      labels && std::any_of(scene.labels.begin(), scene.labels.end(),
                            [](const Label& l) { return l.text_template.has_values(); });
  if ((scene.expressions.empty() && !values) || plan.frames.size() > kMaxChecked) return;
  for (int f : plan.frames) {
    const double t = f / plan.fps;
    const std::vector<PosedNode> posed = pose(scene, t);
    view_at(scene, t, posed);
    for (const Label& label : scene.labels) label_at(scene, label, t);
    if (values) label_texts(scene, posed, t, plan.fps);  // a label value not finite then
  }
}

}  // namespace

int run_animate(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<StopAtOnce> preparing(std::in_place);  // until the first frame is written
  const Scene scene = load_scene_for_images(o.scene, o);
  const AnimationPlan plan = plan_animation(scene, o);
  if (!plan.gif.empty() && plan.shard.count > 1)  // a GIF needs every frame, in order
    throw UsageError{
        "a GIF needs every frame, so it cannot come from one shard: render the shards, "
        "then run `quatray assemble` (or animate --skip-existing --gif FILE)"};
  const RenderSettings base = settings_for(scene, o);
  if (plan.pattern)  // per input file, not per frame: a run may have a billion frames
    for (const std::string& input : scene.input_files)
      if (auto f = frame_named(*plan.pattern, input); f && plan.frames.contains(*f))
        check_not_an_input(scene, plan.pattern->path(*f));
  if (!plan.gif.empty()) check_not_an_input(scene, plan.gif);
  if (plan.pattern && !plan.frames.empty()) check_writable(plan.pattern->path(plan.frames.front()));
  if (!plan.gif.empty()) check_writable(plan.gif);

  check_moments(scene, plan, !o.no_labels);
  Device device(embree_config(o));
  const double first_time = plan.frames.empty() ? 0 : plan.frames.front() / plan.fps;
  InstancedScene instances(device, scene, first_time, /*sequence=*/true);
  preparing.reset();
  std::optional<GifSettings> gif;
  if (!plan.gif.empty()) gif = GifSettings{plan.gif, plan.fps};
  FrameWriter writer(base.width, base.height, base.alpha, gif);
  Progress progress("animate", /*quiet_lines=*/true);
  Timings t;
  std::set<std::string> warned;  // each label warning once, not once a frame
  const int total = static_cast<int>(plan.frames.size());
  for (int n = 0; n < total; ++n) {
    const int f = plan.frames[n];
    if (interrupt_flag()) throw RenderInterrupted();
    const std::string path = plan.pattern ? plan.pattern->path(f) : "";
    std::error_code ec;
    if (o.skip_existing && !path.empty() && std::filesystem::is_regular_file(path, ec)) {
      writer.reuse(path);
      ++t.skipped;
      continue;
    }
    const auto phase = std::chrono::steady_clock::now();
    instances.pose_at(f / plan.fps, shutter_seconds(scene, plan.fps));
    t.pose += seconds_since(phase);
    RenderSettings s = base;
    s.frame = static_cast<uint32_t>(f);
    const auto warn = [&](const std::string& w) {
      if (warned.insert(w).second) progress.warn(w + " (from frame " + std::to_string(f) + ")");
    };
    RenderStats stats;
    Image image = render_posed(
        scene, instances, s, plan.fps, {"", !o.no_labels, warn}, stats,
        [&](int done, int tiles) { progress.update(n * tiles + done, total * tiles); });
    t.trace += stats.seconds;
    t.rays += stats.rays;
    ++t.rendered;
    writer.write(std::move(image), path);
    progress.note("animate: frame " + std::to_string(f) + " (" + std::to_string(n + 1) + "/" +
                  std::to_string(total) + ") " + (path.empty() ? plan.gif : path));
  }
  writer.finish();
  progress.finish();
  print_summary(plan, t, writer.busy_seconds(), seconds_since(start));
  return kExitOk;
}

}  // namespace quatray
