// quatray compare A B: are two images the same within tolerance? (idiff's rules)
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/render_setup.hpp"
#include "image/compare.hpp"

namespace quatray {

CompareThresholds thresholds_for(const Options& o, const CheckSettings* scene) {
  CompareThresholds t;
  auto pick = [](std::optional<double> cli, std::optional<double> from_scene, double fallback) {
    return cli ? *cli : from_scene ? *from_scene : fallback;
  };
  const CheckSettings none;
  const CheckSettings& s = scene ? *scene : none;
  t.fail = pick(o.fail, s.fail, t.fail);
  t.fail_percent = pick(o.fail_percent, s.fail_percent, t.fail_percent);
  t.hard_fail = pick(o.hard_fail, s.hard_fail, t.hard_fail);
  t.warn = pick(o.warn, s.warn, t.warn);
  t.warn_percent = pick(o.warn_percent, s.warn_percent, t.warn_percent);
  return t;
}

namespace {
/// The difference image must not replace what is being compared (often a golden).
void check_diff_not_an_input(const Options& o) {
  namespace fs = std::filesystem;
  if (o.diff.empty()) return;
  std::error_code ec;
  for (const std::string& input : o.inputs)
    if (fs::equivalent(o.diff, input, ec) ||
        fs::weakly_canonical(o.diff, ec) == fs::weakly_canonical(input, ec))
      throw UsageError{"--diff " + o.diff + " is the input " + input +
                       "; refusing to overwrite it"};
}
}  // namespace

int run_compare(const Options& o) {
  check_diff_not_an_input(o);
  const CompareThresholds t = thresholds_for(o, nullptr);
  const Comparison c = compare_image_files(o.inputs[0], o.inputs[1], t);
  if (c.verdict == Verdict::Unreadable) throw UsageError{c.problem};  // exit status 2
  const char* verdict_word = c.verdict == Verdict::Same   ? "PASS"
                             : c.verdict == Verdict::Warn ? "WARNING"
                                                          : "FAILURE";
  std::printf("%s: %s vs %s, %dx%d, %d channels\n%s\n", verdict_word, o.inputs[0].c_str(),
              o.inputs[1].c_str(), c.width, c.height, c.channels, describe(c, t).c_str());
  if (c.verdict == Verdict::Warn)
    std::fprintf(stderr, "quatray: warning: %lld pixels differ by more than %g, within --fail\n",
                 c.warning_pixels, t.warn);
  if (!o.diff.empty()) {
    write_difference_image(o.inputs[0], o.inputs[1], o.diff);
    std::printf("difference image: %s\n", o.diff.c_str());
  }
  return c.verdict == Verdict::Differ ? kExitFailure : kExitOk;  // a warning passes
}

}  // namespace quatray
