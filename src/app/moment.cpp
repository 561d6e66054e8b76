#include "app/moment.hpp"

#include "load/gltf_document.hpp"
#include "load/model_scene.hpp"
#include "overlay/labels.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"
#include "scene/machine.hpp"
#include "scene/moment.hpp"

namespace quatray {

Scene load_scene_or_model(const std::string& path, const LoadOptions& options,
                          const std::string& model_animation) {
  // A glTF model where a scene is expected: the quick look, a scene made around it.
  if (gltf::is_gltf_path(path)) {
    if (!options.sets.empty())
      throw UsageError{"--set " + options.sets.front() + ": a model file has no parameters"};
    return load_model_file(path, model_animation, options.warn);
  }
  if (!model_animation.empty())
    throw UsageError{"--animation " + model_animation +
                     ": only a model file (.gltf, .glb) is played by name; a scene picks with "
                     "its import's \"animation\" key"};
  return load_scene(path, options);
}

Scene load_scene_for_images(const std::string& path, const LoadOptions& options,
                            const std::string& model_animation) {
  LoadOptions drawing = options;
  drawing.check_labels = [](const Scene& scene, Diagnostics& diag, bool values_ready) {
    check_labels(scene, diag, values_ready);
  };
  Scene scene = load_scene_or_model(path, drawing, model_animation);
  if (gltf::is_gltf_path(path)) check_labels(scene);  // the quick look's, made not loaded
  return scene;
}

RenderSettings render_settings(const Scene& scene, const ImageRequest& request) {
  RenderSettings s;
  s.width = request.width.value_or(scene.output.width);
  s.height = request.height.value_or(scene.output.height);
  s.samples = request.samples.value_or(scene.output.samples);
  s.max_depth = request.max_depth.value_or(scene.output.max_depth);
  s.alpha = request.alpha.value_or(scene.output.alpha);
  // Checked before anything is allocated, so a typo in a width fails at once and clearly.
  const std::string problem = image_memory_problem(s.width, s.height, physical_memory());
  if (!problem.empty()) throw UsageError{problem};
  return s;
}

View view_at(const Scene& scene, double t, const std::vector<PosedNode>& posed) {
  return View{camera_at(scene, t, posed), lights_at(scene, t)};
}

Image render_moment(const Scene& scene, const RenderSettings& settings, double t, double fps,
                    const MomentOptions& options, RenderStats& stats,
                    const ProgressCallback& progress) {
  Device device(options.embree_config);
  InstancedScene instances(device, scene, t);
  instances.pose_at(t, shutter_seconds(scene, fps));
  return render_posed(scene, instances, settings, fps, options, stats, progress);
}

Image render_posed(const Scene& scene, const InstancedScene& instances,
                   const RenderSettings& settings, double fps, const MomentOptions& options,
                   RenderStats& stats, const ProgressCallback& progress) {
  const double t = instances.time();
  const std::vector<PosedNode>& posed = instances.posed();
  const View view = view_at(scene, t, posed);
  RenderSettings at_moment = settings;
  at_moment.camera = &view.camera;
  at_moment.lights = &view.lights;
  Image image = render(scene, instances, at_moment, stats, progress);
  // A stop raised while the last tiles were traced: the labels would be drawn for nobody.
  if (settings.stop && settings.stop->load()) throw RenderInterrupted();
  if (options.labels)
    for (const std::string& w :
         draw_labels(scene, t, posed, label_texts(scene, posed, t, fps), image))
      if (options.warn) options.warn(w);
  return image;
}

}  // namespace quatray
