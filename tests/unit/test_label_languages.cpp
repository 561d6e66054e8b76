// Labels in several languages: `text` as a map from language code to text, picked by
// --lang, else output.lang, else each label's first; the errors; Cyrillic drawn as text.
#include <algorithm>

#include "label_scenes.hpp"
#include "label_support.hpp"
#include "loader_support.hpp"
#include "overlay/labels.hpp"
#include "scene/label_text.hpp"

using namespace quatray;
using namespace quatray::test::label_languages;

namespace {

Scene load_in(const std::string& yaml, const std::string& language) {
  return load_scene_text(yaml, "test.yaml", LoadOptions{{}, {}, {}, language, {}, {}});
}

std::vector<std::string> texts_of(const Scene& scene) {
  return label_texts(scene, pose(scene, 0), 0, 24);
}

std::string first_error_in(const std::string& yaml, const std::string& language) {
  try {
    load_in(yaml, language);
  } catch (const SceneError& e) {
    REQUIRE_FALSE(e.messages.empty());
    return e.messages.front();
  }
  FAIL("the scene loaded");
  return "";
}

Image flat() {
  return Image{320, 180, std::vector<glm::vec4>(320 * 180, glm::vec4(0.1f, 0.2f, 0.3f, 1))};
}

}  // namespace

TEST_CASE("A label's language: --lang, else output.lang, else its first", "[labels]") {
  CHECK(texts_of(load_in(kScene + kLabels, "")) ==
        std::vector<std::string>{"Rotation", "q = [0.71, 0.00, 0.00, 0.71]"});
  CHECK(texts_of(load_in(kScene + kLabels, "uk")).front() == "Поворот 90°");
  CHECK(texts_of(load_in(kScene + kLabels, "en")).front() == "Rotation");
  const std::string with_default = "output: {lang: uk}\n" + kScene + kLabels;
  CHECK(texts_of(load_in(with_default, "")).front() == "Поворот 90°");
  CHECK(texts_of(load_in(with_default, "en")).front() == "Rotation");  // --lang wins
  // A plain string serves every language; --lang names any language then.
  CHECK(texts_of(load_in(kScene + kLabels, "uk"))[1] == "q = [0.71, 0.00, 0.00, 0.71]");
  CHECK_NOTHROW(load_in(kScene + "labels: [{text: hi, at: [0, 0]}]\n", "pt-BR"));
  // What the map says, kept.
  const Scene s = load_in(kScene + kLabels, "uk");
  REQUIRE(s.labels[0].translations.size() == 2);
  CHECK(s.labels[0].translations[0].language == "en");
  CHECK(s.labels[0].text == "Поворот {angle(arm):.0f}°");
  CHECK(s.labels[0].text_loc.column == 33);  // the Ukrainian string
}

TEST_CASE("output.lang may come from an included file; the scene's own wins", "[labels]") {
  test::TempDir dir;
  dir.write("common.yaml", "output: {lang: uk}\n");
  const std::string scene = dir.write("s.yaml", "include: [common.yaml]\n" + kScene + kLabels);
  CHECK(texts_of(load_scene(scene)).front() == "Поворот 90°");
  const std::string own =
      dir.write("own.yaml", "include: [common.yaml]\noutput: {lang: en}\n" + kScene + kLabels);
  CHECK(texts_of(load_scene(own)).front() == "Rotation");
}

TEST_CASE("Language errors name the label and the language", "[labels][errors]") {
  CHECK(first_error_in(kScene + kLabels, "de") ==
        "test.yaml:5:12: error: labels[0] has no text in the language \"de\" (it has \"en\", "
        "\"uk\")");
  CHECK(first_error_in("output: {lang: fr}\n" + kScene + kLabels, "") ==
        "test.yaml:6:12: error: labels[0] has no text in the language \"fr\" (it has \"en\", "
        "\"uk\")");
  // An error in the chosen text is at that language's string; the others are not read.
  const std::string bad_uk =
      kScene + "labels: [{text: {en: \"fine\", uk: \"{angle(rm)}\"}, at: [0, 0]}]\n";
  CHECK(first_error_in(bad_uk, "uk") ==
        "test.yaml:4:34: error: unknown node \"rm\" in {angle(rm)} in \"text\" of labels[0] (did "
        "you mean \"arm\"?)");
  CHECK_NOTHROW(load_in(bad_uk, "en"));
  CHECK(first_error_in(kScene + "labels: [{text: {EN: hi}, at: [0, 0]}]\n", "") ==
        "test.yaml:4:18: error: language \"EN\" in \"text\" in labels[0] is not a language code "
        "(two or three lowercase letters, optionally a region: en, uk, pt-BR, es-419)");
  CHECK(first_error_in(kScene + "labels: [{text: {}, at: [0, 0]}]\n", "") ==
        "test.yaml:4:17: error: \"text\" in labels[0] has no language in it");
  CHECK(first_error_in(kScene + "labels: [{text: {en: [1]}, at: [0, 0]}]\n", "") ==
        "test.yaml:4:22: error: \"en\" of \"text\" in labels[0] must be a string, got a list");
  CHECK(first_error_in("output: {lang: english}\n" + kScene, "") ==
        "test.yaml:1:16: error: \"lang\" in output must be a language code (two or three "
        "lowercase letters, optionally a region: en, uk, pt-BR, es-419), got \"english\"");
  for (const char* good : {"en", "uk", "ukr", "pt-BR", "es-419"}) CHECK(is_language_code(good));
  for (const char* bad : {"", "e", "engl", "EN", "en-", "en-gb", "en-GBR", "en_GB", "uk-12"})
    CHECK_FALSE(is_language_code(bad));
}

TEST_CASE("A Ukrainian label is drawn as Cyrillic text, not boxes", "[labels]") {
  const Scene uk = load_in(kScene + kLabels, "uk");
  const Scene en = load_in(kScene + kLabels, "en");
  Image uk_image = flat(), en_image = flat(), plain = flat();
  test::draw_labels(uk, 0, uk_image);
  test::draw_labels(en, 0, en_image);
  CHECK(uk_image.pixels != en_image.pixels);
  // The Ukrainian text shows inside its box, and the other label is the same in both.
  const LabelBox box = test::place_labels(uk, 0, 320, 180).front();
  int inside = 0, second_differs = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) {
      const bool in_box =
          x + 1 > box.x && x < box.x + box.width && y + 1 > box.y && y < box.y + box.height;
      if (uk_image.at(x, y) != plain.at(x, y)) inside += in_box;
      if (y >= 80 && uk_image.at(x, y) != en_image.at(x, y)) ++second_differs;
    }
  CHECK(inside >= box.width * box.height / 20);
  CHECK(second_differs == 0);
  // Every character has a glyph in an installed font (DejaVu has Cyrillic): no boxes.
  const std::string text = texts_of(uk).front();
  CHECK(unknown_glyphs(uk.labels[0], text) == 0);
  CHECK(unknown_glyphs(uk.labels[0], "\U0010FFFD") == 1);  // the check sees a box
}
