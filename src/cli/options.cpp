#include "cli/options.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace quatray {

namespace {

void add_scene_argument(CLI::App& command, Options& o) {
  command.add_option("SCENE", o.scene, "Scene file (.yaml, .yml or .json)")->required();
  command.add_option("--time", o.time, "Moment to show, in seconds (default 0)")
      ->check(CLI::NonNegativeNumber);
}

void add_render_options(CLI::App& render, Options& o) {
  render.add_option("-o,--output", o.output,
                    "Image file; the extension picks the format (png, jpg, tif, exr)");
  render.add_option("--width", o.width, "Image width in pixels")->check(CLI::Range(1, 32768));
  render.add_option("--height", o.height, "Image height in pixels")->check(CLI::Range(1, 32768));
  render.add_option("--samples", o.samples, "Samples per pixel")->check(CLI::Range(1, 65536));
  render.add_option("--max-depth", o.max_depth, "Reflection bounces")->check(CLI::Range(0, 64));
  render.add_option("--threads", o.threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  render.add_flag("--alpha,!--no-alpha", o.alpha, "Background pixels transparent (alpha 0)");
  render.add_option("--isa", o.isa, "Force Embree's code path (sse2, sse4.2, avx, avx2, avx512)")
      ->check(CLI::IsMember({"sse2", "sse4.2", "avx", "avx2", "avx512"}));
}

}  // namespace

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  CLI::App app{"quatray: ray-traced pictures of quaternion rotations"};
  app.set_version_flag("--version", std::string("quatray ") + QUATRAY_VERSION);
  app.require_subcommand(1);
  CLI::App* render = app.add_subcommand("render", "Render a still image of a scene");
  add_scene_argument(*render, o);
  add_render_options(*render, o);
  CLI::App* explain = app.add_subcommand(
      "explain", "Print every node's local and world rotation (quaternion, axis-angle, matrix)");
  add_scene_argument(*explain, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  o.command = render->parsed() ? Command::Render : Command::Explain;
  return std::nullopt;
}

}  // namespace quatray
