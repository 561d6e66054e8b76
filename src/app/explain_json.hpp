#pragma once
// explain's JSON layout, shared by `explain --json`, serve's /explain.json and the
// Python module's Scene.explain(): every node's rotation, locally and in the world, as
// a quaternion, an axis and angle and a matrix, its world position, then each label's
// text, every number in full (%.17g).

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "scene/pose.hpp"
#include "scene/scene.hpp"

namespace quatray {

/// The JSON of the scene at t, piece by piece to `out` (a scene of many copies is never
/// whole in memory): {"time", "nodes": [{"name", "local", "world", "position"}],
/// "labels": [{"index", "text"}]}. Label values (at `fps`) are worked out first, so one
/// that is not finite throws SceneError before anything is written.
void write_explain_json(const Scene& scene, double t, double fps,
                        const std::function<void(const std::string&)>& out);

/// Which copies a shortened layout lists (serve's /api/nodes, for a page that cannot show
/// 8 000 rows): each node's first `first` copies, and the copy named `also` ("NAME[k]",
/// the one selected in the page) wherever it is.
struct CopiesListed {
  std::size_t first = std::numeric_limits<std::size_t>::max();
  std::string also;
};

/// The scene posed at a moment with its labels' texts: what the JSON is written from.
/// Made first, so that whatever can fail (a label value that is not finite: SceneError)
/// fails before a byte is written, and an answer streamed to a client can start with
/// its status.
struct ExplainMoment {
  const Scene* scene = nullptr;  ///< lives as long as the moment is written from
  double t = 0;
  std::vector<PosedNode> posed;
  std::vector<std::string> texts;
};
ExplainMoment explain_moment(const Scene& scene, double t, double fps);

/// The JSON of `moment`, every copy or (when `listed` is given) only those it names; then
/// every node with copies gains "copies": N, how many it has, and the objects listed are
/// explain --json's, byte for byte.
void write_explain_json(const ExplainMoment& moment, const CopiesListed* listed,
                        const std::function<void(const std::string&)>& out);

}  // namespace quatray
