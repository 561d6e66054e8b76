// Label colours: the colours markup gives parts of a label (<span foreground=...>,
// background=...) show in the drawn pixels, exactly (in the files written:
// tests/cli/test_cli_labels.cpp).
#include <array>

#include "label_support.hpp"
#include "loader_support.hpp"
#include "overlay/labels.hpp"
#include "render/srgb.hpp"

using namespace quatray;

namespace {

/// The middle pixel of each run of pixels, left to right along row y, that differ from
/// `background`.
std::vector<glm::vec4> run_middles(const Image& image, int y, const glm::vec4& background) {
  std::vector<glm::vec4> middles;
  for (int x = 0; x < image.width;) {
    if (image.at(x, y) == background) {
      ++x;
      continue;
    }
    const int start = x;
    while (x < image.width && image.at(x, y) != background) ++x;
    middles.push_back(image.at((start + x - 1) / 2, y));
  }
  return middles;
}

}  // namespace

TEST_CASE("Each part of a label shows in the colour its markup gives it", "[labels][colors]") {
  // Six blocks, five colours (two passes of three keys), the label's own red first and last.
  const Scene s = test::load(
      "output: {width: 400, height: 100}\ncamera: {}\nnodes: []\nlabels:\n"
      "  - {text: \"█ <span foreground='#00ff00'>█</span> <span foreground='#0000ff'>█</span> "
      "<span foreground='#ffffff'>█</span> <span foreground='#808080'>█</span> █\", "
      "at: [10, 20], size: 40, color: [1, 0, 0]}\n");
  const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
  Image image{400, 100, std::vector<glm::vec4>(400 * 100, background)};
  test::draw_labels(s, 0, image);
  const LabelBox box = test::place_labels(s, 0, 400, 100)[0];
  const auto middles = run_middles(image, static_cast<int>(box.y + box.height / 2), background);
  REQUIRE(middles.size() == 6);
  const float grey = linear_from_srgb(128.0f / 255.0f);  // #808080 is sRGB, as in CSS
  const std::array<glm::vec3, 6> expected{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0),
                                          glm::vec3(0, 0, 1), glm::vec3(1, 1, 1),
                                          glm::vec3(grey),    glm::vec3(1, 0, 0)};
  for (std::size_t i = 0; i < middles.size(); ++i) {
    INFO("block " << i << ": " << middles[i].r << ", " << middles[i].g << ", " << middles[i].b);
    // Fully covered: the colour exactly, not at Cairo's 8 bits.
    CHECK(middles[i].r == Approx(expected[i].r).margin(1e-5));
    CHECK(middles[i].g == Approx(expected[i].g).margin(1e-5));
    CHECK(middles[i].b == Approx(expected[i].b).margin(1e-5));
    CHECK(middles[i].a == 1.0f);
  }

  SECTION("and a span's background fills its box behind the text") {
    const Scene bg = test::load(
        "output: {width: 400, height: 100}\ncamera: {}\nnodes: []\nlabels:\n"
        "  - {text: \"<span background='#ffff00'>    </span>\", at: [10, 20], size: 40}\n");
    Image yellow{400, 100, std::vector<glm::vec4>(400 * 100, background)};
    test::draw_labels(bg, 0, yellow);
    const LabelBox b = test::place_labels(bg, 0, 400, 100)[0];
    const glm::vec4 p = yellow.at(static_cast<int>(b.x + b.width / 2), static_cast<int>(b.y + 10));
    CHECK(p.r == Approx(1.0f).margin(1e-5));
    CHECK(p.g == Approx(1.0f).margin(1e-5));
    CHECK(p.b == Approx(0.0f).margin(1e-5));
  }
}
