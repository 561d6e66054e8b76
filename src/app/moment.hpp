#pragma once
// What every front end does with a scene (the command line, serve, the Python module):
// load it for making images, work out the image settings, render one moment with its
// labels (app/explain_json.hpp has explain's numbers). A layer of its own above the
// stages (load → scene → accel → render → overlay → image) so that each front end calls
// the same code and so makes the same pixels; it knows nothing of options, signals or
// files written.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accel/instances.hpp"
#include "load/loader.hpp"
#include "render/renderer.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// The scene file at `path`, or the quick-look scene around a glTF model (.gltf, .glb)
/// playing its animation named `model_animation` (empty: its first). Throws SceneError,
/// and UsageError for a --set the scene does not take (or any --set for a model, which
/// has no parameters) or an animation named for a scene file.
Scene load_scene_or_model(const std::string& path, const LoadOptions& options,
                          const std::string& model_animation = "");
/// The same, with what drawing checks before anything renders (the labels' markup and
/// fonts), for the front ends that make images.
Scene load_scene_for_images(const std::string& path, const LoadOptions& options,
                            const std::string& model_animation = "");

/// What a caller asks of an image; unset: the scene's `output` (max_depth included).
struct ImageRequest {
  std::optional<int> width, height, samples, max_depth;
  std::optional<bool> alpha;
};

/// The renderer's settings for the scene and request. Throws UsageError, before anything
/// is allocated, for a size this machine's memory cannot hold.
RenderSettings render_settings(const Scene& scene, const ImageRequest& request);

/// The camera and lights at `t` (expressions of t, a camera following a node).
struct View {
  Camera camera;
  std::vector<Light> lights;
};
View view_at(const Scene& scene, double t, const std::vector<PosedNode>& posed);

/// How render_moment makes its image beyond the settings.
struct MomentOptions {
  std::string embree_config;  ///< rtcNewDevice's configuration ("threads=2,isa=avx2")
  bool labels = true;         ///< draw the scene's labels over the picture
  /// Hears of each label that could not be drawn (compiler-style warning lines).
  std::function<void(const std::string&)> warn;
};

/// Renders the scene at moment t (with motion blur when the camera has a shutter), its
/// labels drawn. `progress`, if given, hears of finished tiles. Throws RenderInterrupted
/// when settings.stop is raised.
Image render_moment(const Scene& scene, const RenderSettings& settings, double t, double fps,
                    const MomentOptions& options, RenderStats& stats,
                    const ProgressCallback& progress = {});

/// The second half of render_moment: the picture of `instances`, already posed
/// (InstancedScene::pose_at, with the camera's shutter), at their moment, and its labels
/// drawn from the nodes posed then. What serve calls with the instances it keeps between
/// requests.
Image render_posed(const Scene& scene, const InstancedScene& instances,
                   const RenderSettings& settings, double fps, const MomentOptions& options,
                   RenderStats& stats, const ProgressCallback& progress = {});

}  // namespace quatray
