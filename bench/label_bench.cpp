#include "label_bench.hpp"

#include "moment_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "load/loader.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"

namespace quatray::bench {

namespace {

using Clock = std::chrono::steady_clock;

/// Microseconds one call of label_texts takes: the best of 20 rounds of `calls` calls.
double microseconds_per_call(const Scene& scene, const std::vector<PosedNode>& posed, double t,
                             int calls) {
  double best = 1e30;
  std::size_t bytes = 0;  // what the texts add up to, so the calls cannot be left out
  for (int round = 0; round < 20; ++round) {
    const auto start = Clock::now();
    for (int i = 0; i < calls; ++i)
      for (const std::string& text : label_texts(scene, posed, t, scene.animation.fps))
        bytes += text.size();
    best = std::min(best, std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  if (bytes == 0 && !scene.labels.empty()) std::printf("(no text)\n");
  return best / calls;
}

/// A label asking every query of `node` (and an expression of t).
Label every_query(const Scene& scene, int node) {
  const std::string& n = scene.nodes[node].name;
  Label label;
  label.text = "{t:.2f} {q(" + n + ")} {local_q(" + n + ")} {angle(" + n + "):.1f} {axis(" + n +
               ")} {euler(" + n + ", XYZ):.1f} {euler(" + n + ", ZYX):.1f} {matrix(" + n +
               "):.2f} {pos(" + n + ")}";
  label.text_template =
      parse_label_template(label.text, expression_names(scene.params),
                           [&](const std::string& name) -> std::optional<NodeRef> {
                             if (name == n) return NodeRef{node};
                             return std::nullopt;
                           });
  return label;
}

}  // namespace

int run_labels(const std::vector<std::string>& scenes) {
  std::printf("%-24s %6s %6s %12s %14s %12s\n", "scene", "nodes", "labels", "texts us",
              "+9 queries us", "pose us");
  for (const std::string& path : scenes) {
    const std::optional<Scene> loaded = load_or_report(path);
    if (!loaded) return 2;
    const Scene& scene = *loaded;
    const double t = scene.output.time;
    const auto pose_start = Clock::now();
    const std::vector<PosedNode> posed = pose(scene, t);
    const double pose_us =
        std::chrono::duration<double, std::micro>(Clock::now() - pose_start).count();
    const double plain = microseconds_per_call(scene, posed, t, 1000);
    double queried = 0;
    if (!scene.nodes.empty()) {
      Scene more = scene;
      more.labels.push_back(every_query(scene, 0));
      queried = microseconds_per_call(more, posed, t, 1000);
    }
    std::printf("%-24s %6zu %6zu %12.2f %14.2f %12.1f\n",
                std::filesystem::path(path).stem().c_str(), scene.nodes.size(), scene.labels.size(),
                plain, queried, pose_us);
  }
  return 0;
}

}  // namespace quatray::bench
