// quatray render: scene file → posed instances → Embree → pixels → image file.
#include <OpenImageIO/imageio.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "accel/instances.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "image/image_file.hpp"
#include "render/renderer.hpp"
#include "scene/diagnostics.hpp"
#include "scene/loader.hpp"

namespace quatray {

namespace {

RenderSettings settings_for(const Scene& scene, const Options& o) {
  RenderSettings s;
  s.width = o.width.value_or(scene.output.width);
  s.height = o.height.value_or(scene.output.height);
  s.samples = o.samples.value_or(scene.output.samples);
  s.max_depth = o.max_depth.value_or(scene.output.max_depth);
  s.alpha = o.alpha.value_or(scene.output.alpha);
  return s;
}

std::string output_path(const Scene& scene, const Options& o) {
  if (!o.output.empty()) return o.output;
  if (!scene.output.file.empty()) return scene.output.file;
  return "out/" + scene.name + ".png";
}

std::string embree_config(const Options& o) {
  std::string config;
  if (o.threads) config += "threads=" + std::to_string(*o.threads);
  if (!o.isa.empty()) config += std::string(config.empty() ? "" : ",") + "isa=" + o.isa;
  return config;
}

/// Fails early, before any rendering, on a path no image could be written to.
void check_writable(const std::string& path) {
  if (!OIIO::ImageOutput::create(path))
    throw ImageWriteError("cannot write " + path + ": " + OIIO::geterror());
  namespace fs = std::filesystem;
  // The nearest existing ancestor must be a writable folder (the rest is created).
  fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  while (!fs::exists(folder, ec) && folder != folder.parent_path()) folder = folder.parent_path();
  if (!fs::is_directory(folder, ec))
    throw ImageWriteError("cannot write " + path + ": " + folder.string() + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw ImageWriteError("cannot write " + path + ": folder " + folder.string() +
                          " is not writable");
}

std::string mega(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f M", x / 1e6);
  return buf;
}

void print_summary(const std::string& path, const RenderSettings& s, const RenderStats& stats,
                   double total_seconds) {
  const double rate = stats.seconds > 0 ? stats.rays.total() / stats.seconds : 0;
  std::fprintf(stderr,
               "quatray: wrote %s: %dx%d, %d spp, %.2f s (render %.2f s), %s rays, %s rays/s "
               "(camera %s, shadow %s, reflection %s)\n",
               path.c_str(), s.width, s.height, s.samples, total_seconds, stats.seconds,
               mega(static_cast<double>(stats.rays.total())).c_str(), mega(rate).c_str(),
               mega(static_cast<double>(stats.rays.camera)).c_str(),
               mega(static_cast<double>(stats.rays.shadow)).c_str(),
               mega(static_cast<double>(stats.rays.reflection)).c_str());
}

}  // namespace

int run_render(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<tbb::global_control> thread_limit;
  if (o.threads)
    thread_limit = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(*o.threads));
  try {
    const Scene scene = load_scene(o.scene);
    const RenderSettings settings = settings_for(scene, o);
    const std::string path = output_path(scene, o);
    check_writable(path);
    Device device(embree_config(o));
    InstancedScene instances(device, scene, pose(scene, o.time));
    Progress progress("render");
    RenderStats stats;
    const Image image = render(scene, instances, settings, stats,
                               [&](int done, int total) { progress.update(done, total); });
    progress.finish();
    write_image(image, path, settings.alpha);
    print_summary(path, settings, stats,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return kExitOk;
  } catch (const SceneError& e) {
    for (const auto& line : e.messages) std::cerr << line << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "quatray: error: " << e.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace quatray
