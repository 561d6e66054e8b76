#include "cli/render_setup.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/interrupt.hpp"
#include "image/image_file.hpp"
#include "load/loader.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

/// What the loader needs from the command line: the folders --allow-path names.
LoadOptions load_options(const Options& o) {
  return LoadOptions{o.allow_paths, o.sets, o.fps, o.lang, {}, {}};
}

}  // namespace

RenderSettings settings_for(const Scene& scene, const Options& o) {
  RenderSettings s = render_settings(scene, {o.width, o.height, o.samples, o.max_depth, o.alpha});
  s.stop = &interrupt_flag();
  return s;
}

std::string embree_config(const Options& o) {
  std::string config;
  if (o.threads) config += "threads=" + std::to_string(*o.threads);
  if (!o.isa.empty()) config += std::string(config.empty() ? "" : ",") + "isa=" + o.isa;
  return config;
}

void check_writable(const std::string& path) {
  const std::string problem = image_format_problem(path);
  if (!problem.empty()) throw ImageWriteError("cannot write " + path + ": " + problem);
  check_folder_writable(path);
}

void check_folder_writable(const std::string& path) {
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

void check_not_an_input(const Scene& scene, const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(output, ec);
  for (const std::string& input : scene.input_files) {
    if (fs::weakly_canonical(input, ec) == out)
      throw UsageError{"the output " + output + " is " +
                       (input == scene.source_path ? "the scene file"
                                                   : "a file the scene reads (" + input + ")") +
                       "; refusing to overwrite it"};
  }
}

double fps_for(const Scene& scene, const Options& o) {
  return o.fps.value_or(scene.animation.fps);
}

double time_for(const Scene& scene, const Options& o) {
  if (o.time) return *o.time;
  if (!o.frame) return scene.output.time;
  // Both are finite and in range, but a frame over a tiny rate (--fps 1e-310) is not;
  // nor is the shutter's end then.
  const double fps = fps_for(scene, o);
  const double time = *o.frame / fps;
  if (!std::isfinite(time) || !std::isfinite(time + scene.camera.shutter / fps)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--frame %d at %.17g frames per second is a moment beyond any time quatray "
                  "can pose (give a larger --fps or --time)",
                  *o.frame, fps);
    throw UsageError{text};
  }
  return time;
}

Scene load_scene_or_model(const std::string& path, const Options& o) {
  return load_scene_or_model(path, load_options(o), o.animation);
}

Scene load_scene_for_images(const std::string& path, const Options& o) {
  return load_scene_for_images(path, load_options(o), o.animation);
}

MomentOptions moment_options(const Options& o) {
  // One write a line: serve renders on several threads at once.
  return MomentOptions{embree_config(o), !o.no_labels,
                       [](const std::string& w) { std::fprintf(stderr, "%s\n", w.c_str()); }};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string mega(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f M", x / 1e6);
  return buf;
}

}  // namespace quatray
