// Checking labels before anything renders: their markup (with values as at t = 0) and
// that the fonts and faces they ask for are installed, so a missing font is a scene
// error with the label's position rather than a picture that differs between machines.
#include <pango/pangofc-font.h>

#include <algorithm>
#include <cctype>

#include "overlay/labels.hpp"
#include "overlay/pango_text.hpp"
#include "scene/diagnostics.hpp"
#include "scene/label_text.hpp"

namespace quatray {

using namespace pango_text;

namespace {

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The font families fontconfig knows on this machine.
std::vector<std::string> installed_families() {
  PangoFontFamily** families = nullptr;
  int count = 0;
  pango_font_map_list_families(pango_cairo_font_map_get_default(), &families, &count);
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.emplace_back(pango_font_family_get_name(families[i]));
  g_free(families);
  return names;
}

/// The faces the label's text asks for that no installed font has, so that fontconfig
/// would fake them (slanting the upright face for <i>, emboldening it for <b>): a
/// rendering that then depends on which fonts a machine happens to have. One entry
/// per faked face, e.g. "DejaVu Sans Oblique".
std::vector<std::string> faked_faces(const Label& label, const std::string& text) {
  const auto [surface, cr] = make_canvas(1, 1);
  // The faces fontconfig picks do not depend on the size: laid out at a modest one, so
  // that a size too large to draw (refused elsewhere) never reaches Pango here.
  const Layout layout = make_layout(cr.get(), label, text, 24);
  std::vector<std::string> faked;
  PangoLayoutIter* iter = pango_layout_get_iter(layout.get());
  do {
    const PangoGlyphItem* run = pango_layout_iter_get_run_readonly(iter);
    if (!run || !PANGO_IS_FC_FONT(run->item->analysis.font)) continue;
    PangoFont* font = run->item->analysis.font;
    FcPattern* pattern = pango_fc_font_get_pattern(PANGO_FC_FONT(font));
    FcMatrix* matrix = nullptr;
    FcBool embolden = FcFalse;
    const bool slanted = FcPatternGetMatrix(pattern, FC_MATRIX, 0, &matrix) == FcResultMatch &&
                         matrix && matrix->xy != 0;
    const bool bolder =
        FcPatternGetBool(pattern, FC_EMBOLDEN, 0, &embolden) == FcResultMatch && embolden;
    if (!slanted && !bolder) continue;
    FontDescription wanted(pango_font_describe(font));
    pango_font_description_unset_fields(wanted.get(), PANGO_FONT_MASK_SIZE);
    char* name = pango_font_description_to_string(wanted.get());
    if (std::find(faked.begin(), faked.end(), name) == faked.end()) faked.emplace_back(name);
    g_free(name);
  } while (pango_layout_iter_next_run(iter));
  pango_layout_iter_free(iter);
  return faked;
}

/// Every label's text with its values as at t = 0, for checking markup and faces before
/// anything renders (a value not finite then is written as nan or inf: it is not an
/// error at a moment nobody draws).
/// Without `values_ready` (the scene has other errors, so it cannot be posed) a label
/// that shows values gets no text: it is not checked yet.
std::vector<std::optional<std::string>> texts_to_check(const Scene& scene, bool values_ready) {
  const bool values = std::any_of(scene.labels.begin(), scene.labels.end(),
                                  [](const Label& l) { return l.text_template.has_values(); });
  const std::vector<PosedNode> posed =
      values && values_ready ? pose(scene, 0) : std::vector<PosedNode>{};
  const std::vector<double> slots = expression_slots(scene.params, scene.animation.fps, 0);
  std::vector<std::optional<std::string>> texts;
  for (const Label& label : scene.labels)
    if (label.text_template.has_values() && !values_ready)
      texts.emplace_back();
    else
      texts.push_back(resolve(label.text_template, scene, posed, slots, NonFinite::Write));
  return texts;
}

}  // namespace

void check_labels(const Scene& scene, Diagnostics& diag, bool values_ready) {
  if (scene.labels.empty()) return;
  const std::vector<std::string> families = installed_families();
  std::vector<std::string> known;
  for (const auto& f : families) known.push_back(lowercase(f));
  const std::vector<std::optional<std::string>> texts = texts_to_check(scene, values_ready);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    const Label& label = scene.labels[i];
    if (!texts[i]) continue;
    const std::string& text = *texts[i];
    const std::string where = "labels[" + std::to_string(i) + "]";
    const std::optional<std::string> bad_markup = markup_error(text);
    const bool markup_ok = !bad_markup;
    if (bad_markup)
      diag.error(label.text_loc,
                 "bad markup in " + in_quotes("text") + " of " + where + ": " + *bad_markup);
    const std::string family = family_of(label);
    if (std::find(known.begin(), known.end(), lowercase(family)) != known.end()) {
      if (!markup_ok) continue;  // reported already
      for (const std::string& face : faked_faces(label, text))
        diag.error(label.text_loc, where + " needs the face " + in_quotes(face) +
                                       ", which is not installed: it would be faked from "
                                       "another face of the family (for DejaVu on Debian: "
                                       "apt-get install fonts-dejavu-extra)");
      continue;
    }
    if (families.empty()) {
      diag.error(label.loc, "no fonts are installed to draw " + where +
                                " (on Debian: apt-get install fonts-dejavu-core)");
    } else if (label.font.empty()) {
      diag.error(label.loc, where + " uses the font " + in_quotes(kDefaultFont) +
                                ", which is not installed (on Debian: apt-get install "
                                "fonts-dejavu-core), or name an installed one with font:");
    } else {
      const std::string guess = closest_match(label.font, families);
      diag.error(label.font_loc,
                 "font " + in_quotes(label.font) + " of " + where + " is not installed" +
                     (guess.empty() ? "" : " (did you mean " + in_quotes(guess) + "?)"));
    }
  }
}

void check_labels(const Scene& scene) {
  Diagnostics diag(scene.source_path);
  check_labels(scene, diag, true);
  if (!diag.empty()) throw SceneError{diag.formatted()};
}

int unknown_glyphs(const Label& label, const std::string& text) {
  const auto [surface, cr] = make_canvas(1, 1);
  return pango_layout_get_unknown_glyphs_count(make_layout(cr.get(), label, text, 24).get());
}

}  // namespace quatray
