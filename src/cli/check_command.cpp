// quatray check: render scenes small and compare them with their golden images.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/frame_plan.hpp"
#include "cli/render_setup.hpp"
#include "image/image_file.hpp"
#include "load/loader.hpp"
#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

namespace fs = std::filesystem;

constexpr int kDefaultWidth = 320;
constexpr int kDefaultSamples = 8;

/// One image to check: a scene at a moment.
struct Moment {
  std::string label;  ///< "showcase" or "gimbal frame 48"
  std::string base;   ///< file name stem: "showcase" or "gimbal.f0048"
  double time = 0;
};

struct Outcome {
  Moment moment;
  Verdict verdict = Verdict::Same;
  std::string figures;
  std::string golden, fresh, diff;  ///< file names in the output folder (failures)
};

std::vector<std::string> scenes_to_check(const Options& o) {
  if (!o.inputs.empty()) return o.inputs;
  std::vector<std::string> scenes;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("scenes", ec))
    if (entry.path().extension() == ".yaml") scenes.push_back(entry.path().string());
  std::sort(scenes.begin(), scenes.end());
  if (scenes.empty()) throw UsageError{"no scenes given and no scenes/*.yaml here"};
  return scenes;
}

std::vector<int> parse_frame_list(const std::string& text) {
  std::vector<int> frames;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    auto range = parse_frame_range(text.substr(start, comma - start));
    if (!range)
      throw UsageError{"--frames must list frames or ranges, e.g. 0,12,24-26; got \"" + text +
                       "\""};
    for (int f = range->first; f <= range->last; ++f) frames.push_back(f);
    start = comma + 1;
  }
  return frames;
}

std::vector<Moment> moments_of(const Scene& scene, const Options& o) {
  std::vector<int> frames = !o.frames.empty() ? parse_frame_list(o.frames) : scene.check.frames;
  const double fps = fps_for(scene, o);
  if (frames.empty() && scene.animation.duration > 0) {
    const std::optional<int> count = frame_count(scene.animation.duration, fps);
    if (!count) throw UsageError{"--fps " + std::to_string(fps) + " makes too many frames"};
    frames = {0, *count / 2, *count - 1};
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  }
  if (frames.empty()) return {{scene.name, scene.name, scene.output.time}};
  std::vector<Moment> moments;
  for (int f : frames) {
    char base[256];
    std::snprintf(base, sizeof base, "%s.f%04d", scene.name.c_str(), f);
    moments.push_back({scene.name + " frame " + std::to_string(f), base, f / fps});
  }
  return moments;
}

RenderSettings test_settings(const Scene& scene, const Options& o) {
  RenderSettings s = settings_for(scene, o);
  s.width = o.width.value_or(scene.check.width.value_or(kDefaultWidth));
  const double aspect = static_cast<double>(scene.output.height) / scene.output.width;
  s.height = o.height.value_or(
      scene.check.height.value_or(std::max(1, static_cast<int>(std::lround(s.width * aspect)))));
  s.samples = o.samples.value_or(scene.check.samples.value_or(kDefaultSamples));
  return s;
}

std::string figures_of(const Comparison& c, const CompareThresholds& t) {
  char text[256];
  std::snprintf(text, sizeof text,
                "%lld pixels (%.4f%%) over %g, worst %.6f at (%d, %d), PSNR %.1f dB",
                c.failing_pixels, c.failing_percent, t.fail, c.worst, c.worst_x, c.worst_y, c.psnr);
  return text;
}

class Checker {
 public:
  explicit Checker(const Options& o) : o_(o), out_(o.check_out) {}

  void check_scene(const std::string& path) {
    Scene scene;
    try {
      scene = load_scene_for_images(path, o_);
    } catch (const SceneError& e) {
      for (const auto& line : e.messages) std::cerr << line << '\n';
      ++scene_errors_;
      return;
    }
    const RenderSettings settings = test_settings(scene, o_);
    const CompareThresholds t = thresholds_for(o_, &scene.check);
    for (const Moment& m : moments_of(scene, o_)) check_moment(scene, settings, t, m);
  }

  int finish() {
    write_report();
    std::printf("check: %d passed, %d failed%s\n", passed_, failed_,
                scene_errors_
                    ? (", " + std::to_string(scene_errors_) + " scenes did not load").c_str()
                    : "");
    if (scene_errors_) return kExitUsage;
    return failed_ ? kExitFailure : kExitOk;
  }

 private:
  void check_moment(const Scene& scene, const RenderSettings& settings, const CompareThresholds& t,
                    const Moment& m) {
    const std::string fresh = (fs::path(out_) / (m.base + ".new.png")).string();
    const std::string golden = (fs::path(o_.golden) / (m.base + ".png")).string();
    RenderStats stats;
    const Image image =
        render_moment(scene, settings, m.time, fps_for(scene, o_), moment_options(o_), stats);
    write_image(image, fresh, settings.alpha);
    std::error_code ec;
    const bool have_golden = fs::is_regular_file(golden, ec);
    if (o_.update) return update(m, image, settings.alpha, fresh, golden, have_golden, t);
    if (!have_golden) {
      fail({m, Verdict::Differ,
            "no golden image " + golden + " (quatray check --update creates it)", "",
            m.base + ".new.png", ""});
      return;
    }
    const Comparison c = compare_image_files(golden, fresh, t);
    if (c.verdict == Verdict::Same || c.verdict == Verdict::Warn) {
      std::printf("PASS  %s: %s\n", m.label.c_str(), figures_of(c, t).c_str());
      ++passed_;
      fs::remove(fresh, ec);
      return;
    }
    const std::string figures = c.verdict == Verdict::Unreadable ? c.problem : figures_of(c, t);
    Outcome outcome{m, c.verdict, figures, m.base + ".golden.png", m.base + ".new.png", ""};
    fs::copy_file(golden, fs::path(out_) / outcome.golden, fs::copy_options::overwrite_existing,
                  ec);
    if (c.verdict == Verdict::Differ) {
      outcome.diff = m.base + ".diff.png";
      write_difference_image(golden, fresh, (fs::path(out_) / outcome.diff).string());
    }
    fail(outcome);
  }

  void update(const Moment& m, const Image& image, bool alpha, const std::string& fresh,
              const std::string& golden, bool have_golden, const CompareThresholds& t) {
    std::error_code ec;
    if (have_golden) {
      const Comparison c = compare_image_files(golden, fresh, t);
      if (c.verdict == Verdict::Same && c.failing_pixels == 0 && c.worst == 0) {
        std::printf("SAME  %s: %s unchanged\n", m.label.c_str(), golden.c_str());
        fs::remove(fresh, ec);
        ++passed_;
        return;
      }
    }
    // Written like a frame (temporary name in the golden folder, every write checked,
    // fsync, rename), not moved from the output folder: a rename across file systems
    // falls back to a copy that a full disk leaves truncated in the golden's place.
    try {
      write_image(image, golden, alpha);
    } catch (const ImageWriteError& e) {
      std::printf("FAIL  %s: %s; the old golden, if any, is kept\n", m.label.c_str(), e.what());
      ++failed_;
      return;
    }
    fs::remove(fresh, ec);
    std::printf("%s %s: %s\n", have_golden ? "UPDATED" : "CREATED", m.label.c_str(),
                golden.c_str());
    ++passed_;
  }

  void fail(const Outcome& outcome) {
    std::printf("FAIL  %s: %s; see %s\n", outcome.moment.label.c_str(), outcome.figures.c_str(),
                (fs::path(out_) / (outcome.diff.empty() ? outcome.fresh : outcome.diff)).c_str());
    failures_.push_back(outcome);
    ++failed_;
  }

  void write_report() const {
    const fs::path report = fs::path(out_) / "report.html";
    std::error_code ec;
    if (failures_.empty()) {
      fs::remove(report, ec);
      return;
    }
    std::ofstream html(report);
    html << "<!doctype html><meta charset=utf-8><title>quatray check</title>\n"
            "<style>body{font-family:sans-serif;margin:1em}td{padding:4px;vertical-align:top}"
            "img{width:360px;image-rendering:pixelated;border:1px solid #ccc}</style>\n"
            "<h1>quatray check: "
         << failures_.size()
         << " image(s) differ</h1>\n<table>\n"
            "<tr><th>golden</th><th>new</th><th>difference (scaled)</th></tr>\n";
    for (const Outcome& f : failures_) {
      html << "<tr><td colspan=3><b>" << f.moment.label << "</b>: " << f.figures
           << "</td></tr>\n<tr>";
      for (const std::string* name : {&f.golden, &f.fresh, &f.diff})
        html << "<td>" << (name->empty() ? "(none)" : "<img src=\"" + *name + "\">") << "</td>";
      html << "</tr>\n";
    }
    html << "</table>\n";
    std::printf("report: %s\n", report.c_str());
  }

  const Options& o_;
  std::string out_;
  std::vector<Outcome> failures_;
  int passed_ = 0, failed_ = 0, scene_errors_ = 0;
};

}  // namespace

int run_check(const Options& o) {
  Checker checker(o);
  for (const std::string& scene : scenes_to_check(o)) checker.check_scene(scene);
  return checker.finish();
}

}  // namespace quatray
