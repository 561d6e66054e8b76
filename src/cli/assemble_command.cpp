// quatray assemble: the last step of an animation rendered in pieces (the shards of a
// render farm, or runs on several machines): checks that every frame file exists and
// decodes whole at the animation's size, then makes the GIF and, where ffmpeg is
// installed, an MP4. Renders nothing: a missing frame is reported, never made here.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>

#include "cli/animation_plan.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "cli/render_setup.hpp"
#include "image/gif_writer.hpp"
#include "image/image_file.hpp"
#include "image/video_writer.hpp"
#include "load/loader.hpp"

namespace quatray {

namespace {

constexpr std::size_t kProblemsListed = 20;

struct Problem {
  int frame;
  std::string what;
  bool missing;  ///< else the file is there but broken or of another size
};

/// The files this run makes: --gif / --mp4, else both beside the frames (the MP4 only
/// where ffmpeg is installed); none with --check-only.
struct Products {
  std::string gif, mp4;
};

/// Whether two paths name one file: the same after normalising, or (for files that
/// exist) one file reached two ways, through a link say.
bool same_path(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal()) return true;
  return fs::equivalent(a, b, ec);
}

Products products_for(const Scene& scene, const AnimationPlan& plan, const Options& o) {
  Products p{o.gif, o.mp4};
  if (o.check_only) {
    if (!p.gif.empty() || !p.mp4.empty())
      throw UsageError{"--check-only makes nothing, so it takes no --gif or --mp4"};
    return p;
  }
  if (p.gif.empty() && p.mp4.empty()) {
    p.gif = beside_frames(scene, plan, ".gif");
    if (VideoWriter::available())
      p.mp4 = beside_frames(scene, plan, ".mp4");
    else
      std::cerr << "quatray: note: ffmpeg is not installed, so no MP4 (apt-get install ffmpeg)\n";
  }
  if (!p.gif.empty() && !p.mp4.empty() && same_path(p.gif, p.mp4))
    throw UsageError{"--gif and --mp4 name the same file (" + p.gif +
                     "): the MP4 would replace the GIF"};
  for (const std::string& file : {p.gif, p.mp4})
    if (!file.empty()) {
      check_not_an_input(scene, file);
      if (frame_named(*plan.pattern, file))
        throw UsageError{file + " is one of the frame files (" + plan.pattern_text +
                         "); refusing to overwrite it"};
      check_folder_writable(file);
    }
  return p;
}

/// --width / --height when given (the scene's size for the other), else the first
/// frame's: a farm's tasks may all have rendered at a size given on their command line.
ImageSize expected_size(const Scene& scene, const AnimationPlan& plan, const Options& o) {
  if (!o.width && !o.height && !plan.frames.empty())
    if (auto first = read_image_size(plan.pattern->path(plan.frames.front()))) return *first;
  const RenderSettings s = settings_for(scene, o);
  return {s.width, s.height};
}

std::string shard_of(int frame, const Options& o) {
  if (!o.shards) return "";
  return " (shard " + std::to_string(frame % *o.shards) + "/" + std::to_string(*o.shards) + ")";
}

void report(const std::vector<Problem>& problems, std::size_t total, const Options& o) {
  std::cerr << "quatray: error: " << problems.size() << " of " << total
            << " frames are missing or unreadable, so nothing was assembled:\n";
  std::set<int> shards;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    if (i < kProblemsListed)
      std::cerr << "  frame " << problems[i].frame << shard_of(problems[i].frame, o) << ": "
                << problems[i].what << '\n';
    if (o.shards) shards.insert(problems[i].frame % *o.shards);
  }
  if (problems.size() > kProblemsListed)
    std::cerr << "  ... and " << problems.size() - kProblemsListed << " more\n";
  const bool unreadable =
      std::any_of(problems.begin(), problems.end(), [](const Problem& p) { return !p.missing; });
  if (unreadable)
    std::cerr << "quatray: --skip-existing keeps a frame file however broken: delete the "
                 "unreadable ones before rendering again\n";
  if (!shards.empty()) {
    std::cerr << "quatray: render shards";
    for (int s : shards) std::cerr << ' ' << s << '/' << *o.shards;
    std::cerr << " again with --skip-existing, then assemble again\n";
  }
}

/// Reads one frame (checking it) into the GIF and MP4 being made, if any.
std::optional<Problem> add_frame(int frame, const std::string& path, ImageSize size, GifWriter* gif,
                                 VideoWriter* mp4) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Problem{frame, path + " is missing", true};
  try {
    const std::vector<unsigned char> rgb = read_rgb8(path, size.width, size.height);
    if (gif) gif->append(rgb);
    if (mp4) mp4->append(rgb);
  } catch (const ImageReadError& e) {
    return Problem{frame, e.what(), false};
  }
  return std::nullopt;
}

std::string size_of(const std::string& file) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  char text[32];
  std::snprintf(text, sizeof text, "%.0f kB", ec ? 0.0 : bytes / 1000.0);
  return text;
}

}  // namespace

int run_assemble(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  interrupt_flag();  // the handlers, before ffmpeg starts
  const Scene scene = load_scene_or_model(o.scene, o);
  const AnimationPlan plan = plan_animation(scene, o);
  if (!plan.pattern)
    throw UsageError{"assemble works on frame files, and \"" + plan.pattern_text +
                     "\" names one GIF: give the frames' pattern with -o"};
  const ImageSize size = expected_size(scene, plan, o);
  const Products products = products_for(scene, plan, o);
  const int count = static_cast<int>(plan.frames.size());
  std::unique_ptr<GifWriter> gif;
  std::unique_ptr<VideoWriter> mp4;
  if (!products.gif.empty())
    gif = std::make_unique<GifWriter>(products.gif, size.width, size.height, plan.fps);
  if (!products.mp4.empty())
    mp4 = std::make_unique<VideoWriter>(products.mp4, size.width, size.height, plan.fps);

  Progress progress("assemble");
  std::vector<Problem> problems;
  for (int n = 0; n < count; ++n) {
    if (interrupt_flag()) throw RenderInterrupted();
    const int f = plan.frames[n];
    if (auto problem = add_frame(f, plan.pattern->path(f), size, gif.get(), mp4.get())) {
      problems.push_back(*problem);
      gif.reset();  // discards the temporary files: no partial GIF or MP4
      mp4.reset();
    }
    progress.update(n + 1, count);
  }
  progress.finish();
  if (!problems.empty()) {
    report(problems, plan.frames.size(), o);
    return kExitFailure;
  }
  if (gif) gif->close();
  if (mp4) mp4->close();
  std::fprintf(stderr, "quatray: %d frames (%s) checked in %.2f s", count,
               plan.pattern_text.c_str(), seconds_since(start));
  for (const std::string& file : {products.gif, products.mp4})
    if (!file.empty()) std::fprintf(stderr, "; wrote %s (%s)", file.c_str(), size_of(file).c_str());
  std::fputc('\n', stderr);
  return kExitOk;
}

}  // namespace quatray
