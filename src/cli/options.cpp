#include "cli/options.hpp"

#include <CLI/CLI.hpp>

#include <cmath>

#include "cli/version.hpp"
#include "scene/label_template.hpp"

namespace quatray {

namespace {

/// --allow-path and --set: what every command that loads scenes takes.
void add_scene_reading_options(CLI::App& command, Options& o) {
  command
      .add_option("--allow-path", o.allow_paths,
                  "A folder the scene may read files from besides its own (repeatable; "
                  "also QUATRAY_ALLOW_PATHS=DIR:DIR)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command
      .add_option("--set", o.sets,
                  "NAME=VALUE: a new value for the scene's parameter NAME (repeatable; a "
                  "number or a list such as [1,0,0])")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

/// A finite number, above zero when `positive`, else not below it. CLI11's own number
/// checks compare, and NaN fails every comparison, so "nan" passed them ("inf" too).
CLI::Validator finite_number(bool positive) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "not a number: " + text;
        if (!std::isfinite(value)) return "must be a finite number, got " + text;
        if (positive ? !(value > 0) : !(value >= 0))
          return std::string("must be ") + (positive ? "positive" : "zero or more") + ", got " +
                 text;
        return "";
      },
      positive ? "POSITIVE" : "NONNEGATIVE");
}
const CLI::Validator kPositive = finite_number(true);
const CLI::Validator kNonNegative = finite_number(false);

/// --lang CODE: on every command that draws or explains labels.
void add_lang_option(CLI::App& command, Options& o) {
  command
      .add_option("--lang", o.lang,
                  "Language of the labels whose text is a map of languages (default: the "
                  "scene's output.lang, else each label's first)")
      ->check(CLI::Validator(
          [](std::string& code) -> std::string {
            return is_language_code(code)
                       ? ""
                       : std::string("not a language code (") + kLanguageCodeForm + "): " + code;
          },
          "CODE"));
}

void add_scene_argument(CLI::App& command, Options& o) {
  command.add_option("SCENE", o.scene, "Scene file (.yaml, .yml or .json)")->required();
  command.add_option("--animation", o.animation,
                     "A model file's animation to play (default: its first)");
  add_scene_reading_options(command, o);
}

void add_moment_options(CLI::App& command, Options& o) {
  auto* time = command.add_option("--time", o.time, "Moment to show, in seconds (default 0)")
                   ->check(kNonNegative);
  command.add_option("--frame", o.frame, "Moment to show as a frame number (time = frame / fps)")
      ->check(CLI::NonNegativeNumber)
      ->excludes(time);
  command.add_option("--fps", o.fps, "Frames per second for --frame (default: the scene's)")
      ->check(kPositive);
}

void add_image_options(CLI::App& command, Options& o) {
  command.add_option("--width", o.width, "Image width in pixels")->check(CLI::Range(1, 32768));
  command.add_option("--height", o.height, "Image height in pixels")->check(CLI::Range(1, 32768));
  command.add_option("--samples", o.samples, "Samples per pixel")->check(CLI::Range(1, 65536));
  command.add_option("--max-depth", o.max_depth, "Reflection bounces")->check(CLI::Range(0, 64));
  command.add_option("--threads", o.threads, "Threads for rendering (default: all cores)")
      ->check(CLI::Range(1, 1024));
  // A callback, not add_flag(o.alpha): CLI11 2.1 sets a std::optional<bool> flag to false
  // when it is not given, which hid the scene's output.alpha.
  command.add_flag_function(
      "--alpha,!--no-alpha", [&o](std::int64_t count) { o.alpha = count > 0; },
      "Background pixels transparent (alpha 0; default: the scene's output.alpha)");
  command.add_flag("--no-labels", o.no_labels, "Leave the scene's labels off the image");
  command.add_option("--isa", o.isa, "Force Embree's code path (sse2, sse4.2, avx, avx2, avx512)")
      ->check(CLI::IsMember({"sse2", "sse4.2", "avx", "avx2", "avx512"}));
}

void add_frame_options(CLI::App& command, Options& o) {
  command.add_option("--frames", o.frames, "Frames: A-B (inclusive) or A");
  command.add_option("--fps", o.fps, "Frames per second (default: the scene's)")->check(kPositive);
  command.add_option("--duration", o.duration, "Seconds to animate (default: the scene's)")
      ->check(kPositive);
}

void add_animate_options(CLI::App& animate, Options& o) {
  animate.add_option("-o,--output", o.output,
                     "Frame file pattern: #### or %04d becomes the frame number; a .gif name "
                     "without one makes one animated GIF (default: the scene's output.frames)");
  add_frame_options(animate, o);
  animate.add_option("--shard", o.shard, "Render only frames f with f mod N = I, given as I/N");
  animate.add_flag("--skip-existing", o.skip_existing, "Keep frames whose file already exists");
  animate.add_option("--gif", o.gif, "Also assemble the frames into this looping GIF");
}

void add_assemble_options(CLI::App& assemble, Options& o) {
  assemble.add_option("-o,--output", o.output,
                      "Frame file pattern the frames were rendered to (default: the scene's "
                      "output.frames)");
  add_frame_options(assemble, o);
  assemble.add_option("--gif", o.gif,
                      "Looping GIF to make (default: <scene name>.gif beside the frames)");
  assemble.add_option("--mp4", o.mp4,
                      "H.264 MP4 to make through ffmpeg (default: <scene name>.mp4 beside the "
                      "frames, when ffmpeg is installed and no --gif is given)");
  assemble.add_flag("--check-only", o.check_only, "Only check that every frame is there and whole");
  assemble
      .add_option("--shards", o.shards,
                  "The frames came from N shards: name the shard of each missing one")
      ->check(CLI::PositiveNumber);
  assemble.add_option("--width", o.width, "Image width the frames must have")
      ->check(CLI::Range(1, 32768));
  assemble.add_option("--height", o.height, "Image height the frames must have")
      ->check(CLI::Range(1, 32768));
}

void add_threshold_options(CLI::App& command, Options& o) {
  command
      .add_option("--fail", o.fail,
                  "A value differing by more than this fails its pixel (default 0.004)")
      ->check(kNonNegative);
  command
      .add_option("--fail-percent", o.fail_percent,
                  "Images differ when more than this % of pixels fail (default 0.02)")
      ->check(kNonNegative);
  command
      .add_option("--hard-fail", o.hard_fail,
                  "Images differ when any value differs by more than this (default 0.25)")
      ->check(kNonNegative);
  command.add_option("--warn", o.warn, "A value differing by more than this warns (default 0.004)")
      ->check(kNonNegative);
  command
      .add_option("--warn-percent", o.warn_percent,
                  "Warn when more than this % of pixels warn (default 0)")
      ->check(kNonNegative);
}

void add_check_options(CLI::App& check, Options& o) {
  check.add_option("SCENES", o.inputs, "Scenes to check (default: every scenes/*.yaml)");
  add_scene_reading_options(check, o);
  check.add_option("--golden", o.golden, "Folder of golden images (default tests/golden)");
  check.add_option("--out", o.check_out, "Where failures and report.html go (default out/check)");
  check.add_option("--frames", o.frames, "Frames of animated scenes to check, e.g. 0,24,48");
  check.add_flag("--update", o.update, "Rewrite the goldens from new renders");
  check.add_option("--width", o.width, "Test image width")->check(CLI::Range(1, 32768));
  check.add_option("--height", o.height, "Test image height")->check(CLI::Range(1, 32768));
  check.add_option("--samples", o.samples, "Test samples per pixel")->check(CLI::Range(1, 65536));
  check.add_option("--threads", o.threads, "Threads for rendering (default: all cores)")
      ->check(CLI::Range(1, 1024));
  check.add_option("--isa", o.isa, "Force Embree's code path (sse2, sse4.2, avx, avx2, avx512)")
      ->check(CLI::IsMember({"sse2", "sse4.2", "avx", "avx2", "avx512"}));
  add_threshold_options(check, o);
}

}  // namespace

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  CLI::App app{"quatray: ray-traced pictures of quaternion rotations", "quatray"};
  app.set_version_flag("--version", version_report,
                       "Print the version, the commit and the libraries' versions");
  app.require_subcommand(1);
  CLI::App* render = app.add_subcommand("render", "Render a still image of a scene");
  add_scene_argument(*render, o);
  render->add_option("-o,--output", o.output,
                     "Image file; the extension picks the format (png, jpg, tif, exr; pdf and "
                     "svg for slides: the picture with the labels as vector text)");
  render
      ->add_option("--labels-only", o.labels_only,
                   "Write only the label layer, on a transparent page (.pdf or .svg), for a "
                   "slide that puts its own picture under it")
      ->check([](const std::string& v) {
        const std::string lower = v.size() > 4 ? v.substr(v.size() - 4) : v;
        return lower == ".pdf" || lower == ".svg" || lower == ".PDF" || lower == ".SVG"
                   ? std::string()
                   : "must name a .pdf or .svg file, got " + v;
      });
  add_moment_options(*render, o);
  add_image_options(*render, o);
  add_lang_option(*render, o);
  CLI::App* animate = app.add_subcommand("animate", "Render the frames of an animation");
  add_scene_argument(*animate, o);
  add_animate_options(*animate, o);
  add_image_options(*animate, o);
  add_lang_option(*animate, o);
  CLI::App* assemble = app.add_subcommand(
      "assemble",
      "Check that every frame of an animation is there and whole, then make its GIF and MP4");
  add_scene_argument(*assemble, o);
  add_assemble_options(*assemble, o);
  CLI::App* explain = app.add_subcommand(
      "explain", "Print every node's local and world rotation (quaternion, axis-angle, matrix)");
  add_scene_argument(*explain, o);
  add_moment_options(*explain, o);
  add_lang_option(*explain, o);
  explain->add_flag("--json", o.json,
                    "Print one JSON object (time, nodes, labels) with every number in full");
  CLI::App* export_ = app.add_subcommand(
      "export", "Write the scene at one moment as one triangle mesh in world space (PLY or OBJ)");
  add_scene_argument(*export_, o);
  export_
      ->add_option("-o,--output", o.output,
                   "Mesh file: .ply (binary, float x y z, int indices) or .obj")
      ->required();
  add_moment_options(*export_, o);
  add_lang_option(*export_, o);
  CLI::App* compare =
      app.add_subcommand("compare", "Compare two images (exit 0 same, 1 different, 2 unreadable)");
  compare->add_option("A", o.inputs, "Two images")->required()->expected(2);
  compare->add_option("--diff", o.diff,
                      "Write a difference image, scaled so small differences show");
  add_threshold_options(*compare, o);
  CLI::App* check =
      app.add_subcommand("check", "Render scenes small and compare them with golden images");
  add_check_options(*check, o);
  add_lang_option(*check, o);
  CLI::App* serve = app.add_subcommand(
      "serve",
      "Serve an interactive explorer of the scene in the browser, live while it is edited");
  add_scene_argument(*serve, o);
  serve->add_option("--port", o.port, "TCP port (default 8642; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  serve->add_option("--host", o.host,
                    "Address to listen on (default 127.0.0.1: this machine only; another "
                    "address lets anyone who reaches it render)");
  add_lang_option(*serve, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Prints the help, the version or the usage error; only the last is a failure
    // (exit 2, whatever CLI11's own code for it).
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  o.command = app.get_subcommands().front()->get_name();
  return std::nullopt;
}

}  // namespace quatray
