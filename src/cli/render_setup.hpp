#pragma once
// What the commands share: the scene loaded and the settings worked out from scene and
// options, the Embree device configuration, output checks and the summary.

#include <chrono>
#include <string>

#include "app/moment.hpp"
#include "cli/options.hpp"
#include "load/loader.hpp"
#include "render/renderer.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

/// The app layer's loading (app/moment.hpp) with the command line's --allow-path and --set.
Scene load_scene_or_model(const std::string& path, const Options& o);
/// The same, with its labels checked (for the commands that draw).
Scene load_scene_for_images(const std::string& path, const Options& o);

/// Image settings: the command line over the scene's `output`.
RenderSettings settings_for(const Scene& scene, const Options& options);

/// Embree's device configuration for --threads and --isa.
std::string embree_config(const Options& options);

/// Throws ImageWriteError, before any rendering, for a path no image could be written to.
void check_writable(const std::string& path);
/// The same for a file of any kind (not only images): its folder can be made and written.
void check_folder_writable(const std::string& path);

/// Throws UsageError when an output path is a file the scene reads (the scene file, a
/// mesh, an instances CSV): a slip of -o must not destroy the input.
void check_not_an_input(const Scene& scene, const std::string& output);

/// The frames per second an animation or --frame uses: --fps, else the scene's.
double fps_for(const Scene& scene, const Options& options);

/// The moment --time or --frame asks for (by default the scene's output.time, 0 unless set).
double time_for(const Scene& scene, const Options& options);

/// How --threads, --isa and --no-labels ask render_moment to work; label warnings go to
/// stderr.
MomentOptions moment_options(const Options& options);

/// Seconds from `start` until now, for the summaries.
double seconds_since(std::chrono::steady_clock::time_point start);

/// "12.34 M" for a count.
std::string mega(double count);

}  // namespace quatray
