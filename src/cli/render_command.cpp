// quatray render: scene file → posed instances → Embree → pixels → image file.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "accel/instances.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/render_setup.hpp"
#include "image/image_file.hpp"
#include "load/loader.hpp"
#include "scene/diagnostics.hpp"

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

int render_still(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = load_scene_for_images(o.scene, o);
  const RenderSettings settings = settings_for(scene, o);
  const std::string path = output_path(scene, o);
  check_not_an_input(scene, path);
  check_writable(path);
  Progress progress("render");
  RenderStats stats;
  const Image image =
      render_moment(scene, settings, time_for(scene, o), fps_for(scene, o), o, stats,
                    [&](int done, int total) { progress.update(done, total); });
  progress.finish();
  write_image(image, path, settings.alpha);
  print_summary(path, settings, stats,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return kExitOk;
}

}  // namespace

int run_render(const Options& o) {
  const auto limit = thread_limit(o);
  return exit_status_of([&] { return render_still(o); });
}

}  // namespace quatray
