// quatray render: scene file → posed instances → Embree → pixels → image file.
#include <chrono>
#include <cstdio>
#include <optional>

#include "accel/instances.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "cli/render_setup.hpp"
#include "image/image_file.hpp"
#include "image/output_file.hpp"
#include "load/loader.hpp"
#include "overlay/vector_page.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"
#include "scene/moment.hpp"
#include "scene/pose.hpp"

namespace quatray {

namespace {

std::string output_path(const Scene& scene, const Options& o) {
  if (!o.output.empty()) return o.output;
  if (!scene.output.file.empty()) return scene.output.file;
  return "out/" + scene.name + ".png";
}

void print_summary(const std::string& path, const RenderSettings& s, const RenderStats& stats,
                   double total_seconds) {
  const double rate = stats.seconds > 0 ? stats.rays.total() / stats.seconds : 0;
  std::fprintf(stderr,
               "quatray: wrote %s: %dx%d, %d spp, %.2f s (render %.2f s), %srays, %srays/s "
               "(camera %s, shadow %s, reflection %s) frame_s=%.4f\n",
               path.c_str(), s.width, s.height, s.samples, total_seconds, stats.seconds,
               mega(static_cast<double>(stats.rays.total())).c_str(), mega(rate).c_str(),
               mega(static_cast<double>(stats.rays.camera)).c_str(),
               mega(static_cast<double>(stats.rays.shadow)).c_str(),
               mega(static_cast<double>(stats.rays.reflection)).c_str(), stats.seconds);
}

/// A slide's page (.pdf, .svg): the picture, if any, with the labels as vector text,
/// written through OutputFile.
/// `posed`: the scene posed at time_for(scene, o).
void write_page(const Scene& scene, const Options& o, const RenderSettings& s,
                const std::string& path, const std::vector<PosedNode>& posed, const Image* image) {
  const double t = time_for(scene, o);
  const Scene unlabelled;  // --no-labels: the picture alone
  const Scene& labelled = o.no_labels ? unlabelled : scene;
  const std::vector<std::string> texts = label_texts(labelled, posed, t, fps_for(scene, o));
  OutputFile file(path);
  write_vector_page(file.temporary(), labelled, t, posed, texts, s.width, s.height, image);
  file.commit();
}

int render_labels_only(const Options& o) {
  const Scene scene = load_scene_for_images(o.scene, o);
  const RenderSettings settings = settings_for(scene, o);
  check_not_an_input(scene, o.labels_only);
  check_folder_writable(o.labels_only);
  write_page(scene, o, settings, o.labels_only, pose(scene, time_for(scene, o)), nullptr);
  std::fprintf(stderr, "quatray: wrote %s: the labels of a %dx%d image\n", o.labels_only.c_str(),
               settings.width, settings.height);
  return kExitOk;
}

}  // namespace

int run_render(const Options& o) {
  if (!o.labels_only.empty() && o.output.empty()) return render_labels_only(o);
  if (!o.labels_only.empty()) render_labels_only(o);
  const auto start = std::chrono::steady_clock::now();
  std::optional<StopAtOnce> preparing(std::in_place);  // until the first byte is written
  const Scene scene = load_scene_for_images(o.scene, o);
  const RenderSettings settings = settings_for(scene, o);
  const std::string path = output_path(scene, o);
  const bool page = is_vector_page_path(path);
  check_not_an_input(scene, path);
  if (page)
    check_folder_writable(path);
  else
    check_writable(path);
  Progress progress("render");
  RenderStats stats;
  Options picture_only = o;
  picture_only.no_labels = o.no_labels || page;  // a page draws them as vector text
  // render_moment's steps, spelled out: a page's labels need the nodes posed.
  const double t = time_for(scene, o), fps = fps_for(scene, o);
  Device device(embree_config(o));
  InstancedScene instances(device, scene, t);
  instances.pose_at(t, shutter_seconds(scene, fps));
  const Image image =
      render_posed(scene, instances, settings, fps, moment_options(picture_only), stats,
                   [&](int done, int total) { progress.update(done, total); });
  preparing.reset();
  progress.finish();
  if (page)
    write_page(scene, o, settings, path, instances.posed(), &image);
  else
    write_image(image, path, settings.alpha);
  print_summary(path, settings, stats, seconds_since(start));
  return kExitOk;
}

}  // namespace quatray
