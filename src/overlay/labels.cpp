#include "overlay/labels.hpp"

#include <pango/pangocairo.h>
#include <pango/pangofc-font.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "render/camera.hpp"
#include "render/srgb.hpp"
#include "scene/diagnostics.hpp"
#include "scene/moment.hpp"
#include "scene/pose.hpp"

namespace quatray {

namespace {

constexpr const char* kDefaultFont = "DejaVu Sans";
/// Pango measures in ints of 1/1024 pixel: far beyond any image, but a text size past
/// this would overflow them.
constexpr double kMaxLabelPixels = 100000;
/// The coverage mask is drawn in tiles no larger than this: Cairo refuses surfaces
/// wider or taller than 32767 pixels, and a tile this size is 16 MiB.
constexpr int kMaskTile = 4096;

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Surface = std::unique_ptr<cairo_surface_t, Deleter<cairo_surface_t, cairo_surface_destroy>>;
using Cairo = std::unique_ptr<cairo_t, Deleter<cairo_t, cairo_destroy>>;
using FontDescription = std::unique_ptr<PangoFontDescription,
                                        Deleter<PangoFontDescription, pango_font_description_free>>;
void unref(PangoLayout* p) {
  g_object_unref(p);
}
using Layout = std::unique_ptr<PangoLayout, Deleter<PangoLayout, unref>>;

/// What Cairo says went wrong, or nothing (a failed surface or context does nothing and
/// returns no data, so every one is checked before it is used).
std::optional<std::string> cairo_problem(cairo_surface_t* surface, cairo_t* cr) {
  cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS && cr) status = cairo_status(cr);
  if (status == CAIRO_STATUS_SUCCESS) return std::nullopt;
  return std::string(cairo_status_to_string(status));
}

/// An A8 surface and a context on it; throws std::runtime_error when Cairo cannot make them.
std::pair<Surface, Cairo> make_canvas(int width, int height) {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, width, height));
  Cairo cr(cairo_create(surface.get()));
  if (auto problem = cairo_problem(surface.get(), cr.get()))
    throw std::runtime_error("Cairo cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " surface: " + *problem);
  return {std::move(surface), std::move(cr)};
}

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

/// GLib's message without its "Error on line 1 char 16: " (counted in the markup
/// Pango wraps the text in, not in the scene file).
std::string markup_problem(const GError* error) {
  std::string message = error ? error->message : "unknown error";
  const std::size_t colon = message.find(": ");
  if (message.rfind("Error on line ", 0) == 0 && colon != std::string::npos)
    message.erase(0, colon + 2);
  return message;
}

std::string family_of(const Label& label) {
  return label.font.empty() ? kDefaultFont : label.font;
}

/// A Pango layout of the label's text on `cr`, with hinting off so that text lands
/// where its metrics say at any size (and the same way at every position).
Layout make_layout(cairo_t* cr, const Label& label) {
  Layout layout(pango_cairo_create_layout(cr));
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  pango_cairo_context_set_font_options(pango_layout_get_context(layout.get()), options);
  cairo_font_options_destroy(options);
  FontDescription font(pango_font_description_new());
  pango_font_description_set_family(font.get(), family_of(label).c_str());
  pango_font_description_set_absolute_size(font.get(), label.size * PANGO_SCALE);
  pango_layout_set_font_description(layout.get(), font.get());
  pango_layout_set_markup(layout.get(), label.text.c_str(), -1);
  // Lines of a several-line label line up the way the label does.
  pango_layout_set_alignment(layout.get(), label.align == LabelAlign::Center  ? PANGO_ALIGN_CENTER
                                           : label.align == LabelAlign::Right ? PANGO_ALIGN_RIGHT
                                                                              : PANGO_ALIGN_LEFT);
  return layout;
}

/// The logical size of the label's text, in pixels.
glm::dvec2 text_size(const Label& label) {
  const auto [surface, cr] = make_canvas(1, 1);
  const Layout layout = make_layout(cr.get(), label);
  PangoRectangle logical;
  pango_layout_get_extents(layout.get(), nullptr, &logical);
  return {logical.width / double(PANGO_SCALE), logical.height / double(PANGO_SCALE)};
}

/// The faces the label's text asks for that no installed font has, so that fontconfig
/// would fake them (slanting the upright face for <i>, emboldening it for <b>): a
/// rendering that then depends on which fonts a machine happens to have. One entry
/// per faked face, e.g. "DejaVu Sans Oblique".
std::vector<std::string> faked_faces(const Label& label) {
  const auto [surface, cr] = make_canvas(1, 1);
  // The faces fontconfig picks do not depend on the size: laid out at a modest one, so
  // that a size too large to draw (refused elsewhere) never reaches Pango here.
  Label modest = label;
  modest.size = 24;
  const Layout layout = make_layout(cr.get(), modest);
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

/// Text of coverage c over a premultiplied linear pixel, blended in sRGB.
void blend(glm::vec4& pixel, const glm::vec3& text_srgb, float c) {
  const float alpha = c + pixel.a * (1.0f - c);
  if (alpha <= 0.0f) return;
  for (int k = 0; k < 3; ++k) {
    const float under = pixel.a > 0.0f ? srgb_from_linear(pixel[k] / pixel.a) : 0.0f;
    const float over = (text_srgb[k] * c + under * pixel.a * (1.0f - c)) / alpha;
    pixel[k] = linear_from_srgb(over) * alpha;
  }
  pixel.a = alpha;
}

/// Draws the label's text into the part of `image` it covers, tile by tile (so that no
/// text, however large, needs a mask wider than Cairo allows). Throws
/// std::runtime_error with Cairo's words when Cairo fails.
void draw_label(const Label& label, const LabelBox& box, Image& image) {
  // One layout: measured on a 1x1 surface first (the mask's size depends on it), then
  // moved to each tile's context.
  const auto [probe, probe_cr] = make_canvas(1, 1);
  const Layout layout = make_layout(probe_cr.get(), label);
  PangoRectangle ink, logical;
  pango_layout_get_extents(layout.get(), &ink, &logical);
  // Where the layout's origin goes so that its logical box's corner is at the box's.
  const double origin_x = box.x - logical.x / double(PANGO_SCALE);
  const double origin_y = box.y - logical.y / double(PANGO_SCALE);
  // The coverage mask spans the logical and the ink box (italics overhang), with a
  // pixel to spare, at whole pixels; the fractions of a pixel move the text within it.
  // Only its part inside the image is drawn.
  const double left = std::min(box.x, origin_x + ink.x / double(PANGO_SCALE));
  const double top = std::min(box.y, origin_y + ink.y / double(PANGO_SCALE));
  const double right =
      std::max(box.x + box.width, origin_x + (ink.x + ink.width) / double(PANGO_SCALE));
  const double bottom =
      std::max(box.y + box.height, origin_y + (ink.y + ink.height) / double(PANGO_SCALE));
  const int x0 = static_cast<int>(std::clamp(std::floor(left) - 1, 0.0, double(image.width)));
  const int y0 = static_cast<int>(std::clamp(std::floor(top) - 1, 0.0, double(image.height)));
  const int x1 = static_cast<int>(std::clamp(std::ceil(right) + 1, 0.0, double(image.width)));
  const int y1 = static_cast<int>(std::clamp(std::ceil(bottom) + 1, 0.0, double(image.height)));
  const glm::vec3 color(srgb_from_linear(static_cast<float>(label.color.r)),
                        srgb_from_linear(static_cast<float>(label.color.g)),
                        srgb_from_linear(static_cast<float>(label.color.b)));
  for (int ty = y0; ty < y1; ty += kMaskTile)
    for (int tx = x0; tx < x1; tx += kMaskTile) {
      const int w = std::min(kMaskTile, x1 - tx), h = std::min(kMaskTile, y1 - ty);
      const auto [surface, cr] = make_canvas(w, h);
      pango_cairo_update_layout(cr.get(), layout.get());
      cairo_move_to(cr.get(), origin_x - tx, origin_y - ty);
      cairo_set_source_rgba(cr.get(), 1, 1, 1, 1);
      pango_cairo_show_layout(cr.get(), layout.get());
      cairo_surface_flush(surface.get());
      if (auto problem = cairo_problem(surface.get(), cr.get()))
        throw std::runtime_error("Cairo cannot draw the text: " + *problem);
      const unsigned char* mask = cairo_image_surface_get_data(surface.get());
      const int stride = cairo_image_surface_get_stride(surface.get());
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (const unsigned char c = mask[j * stride + i])
            blend(image.at(tx + i, ty + j), color, c / 255.0f);
    }
}

/// A problem with labels[index] as a scene error at the label.
SceneError label_error(const Scene& scene, std::size_t index, const std::string& problem) {
  return scene_error_at(scene, scene.labels[index].loc,
                        "labels[" + std::to_string(index) + "] cannot be drawn: " + problem);
}

}  // namespace

void check_labels(const Scene& scene) {
  if (scene.labels.empty()) return;
  Diagnostics diag(scene.source_path);
  const std::vector<std::string> families = installed_families();
  std::vector<std::string> known;
  for (const auto& f : families) known.push_back(lowercase(f));
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    const Label& label = scene.labels[i];
    const std::string where = "labels[" + std::to_string(i) + "]";
    GError* error = nullptr;
    const bool markup_ok =
        pango_parse_markup(label.text.c_str(), -1, 0, nullptr, nullptr, nullptr, &error);
    if (!markup_ok) {
      diag.error(label.text_loc, "bad markup in " + in_quotes("text") + " of " + where + ": " +
                                     markup_problem(error));
      g_clear_error(&error);
    }
    const std::string family = family_of(label);
    if (std::find(known.begin(), known.end(), lowercase(family)) != known.end()) {
      if (!markup_ok) continue;  // reported already
      for (const std::string& face : faked_faces(label))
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
  if (!diag.empty()) throw SceneError{diag.formatted()};
}

std::vector<LabelBox> place_labels(const Scene& scene, double time, int width, int height) {
  std::vector<LabelBox> boxes;
  if (scene.labels.empty()) return boxes;
  const bool anchored = std::any_of(scene.labels.begin(), scene.labels.end(),
                                    [](const Label& l) { return l.anchor_node >= 0; });
  const bool follows = scene.camera.look_at_node >= 0;
  const std::vector<PosedNode> posed =
      anchored || follows ? pose(scene, time) : std::vector<PosedNode>{};
  const CameraModel camera(camera_at(scene, time, posed), width, height);
  // Positions and sizes are pixels of the image the scene's `output` describes; an
  // image made at another size (--width, check) gets them scaled to match.
  const glm::dvec2 scale(double(width) / scene.output.width, double(height) / scene.output.height);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    const Label label = label_at(scene, scene.labels[i], time);
    Label scaled = label;
    scaled.size = label.size * scale.y;
    if (!(scaled.size <= kMaxLabelPixels)) {
      char text[96];
      std::snprintf(text, sizeof text, "its size is %g pixels, more than %g", scaled.size,
                    kMaxLabelPixels);
      throw label_error(scene, i, text);
    }
    LabelBox box;
    glm::dvec2 point = label.at * scale;
    box.visible = true;
    if (label.anchor_node >= 0) {
      const auto projected =
          camera.project(glm::dvec3(posed[label.anchor_node].world_from_local[3]));
      box.visible = projected.has_value();
      if (projected) point = *projected;
    }
    glm::dvec2 size;
    try {
      size = text_size(scaled);
    } catch (const std::runtime_error& e) {
      throw label_error(scene, i, e.what());
    }
    point += label.offset * scale;
    if (label.align == LabelAlign::Center) point.x -= size.x / 2;
    if (label.align == LabelAlign::Right) point.x -= size.x;
    box.x = point.x, box.y = point.y, box.width = size.x, box.height = size.y;
    box.size = scaled.size;
    boxes.push_back(box);
  }
  return boxes;
}

namespace {
std::vector<std::string> warnings_for(const Scene& scene, const std::vector<LabelBox>& boxes,
                                      int width, int height) {
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const LabelBox& b = boxes[i];
    const Label& label = scene.labels[i];
    std::string problem;
    if (!b.visible)
      problem = "its anchor " + in_quotes(label.anchor) + " is behind the camera";
    else if (b.x >= width || b.y >= height || b.x + b.width <= 0 || b.y + b.height <= 0)
      problem = "it lies outside the image";
    if (problem.empty()) continue;
    char at[64];
    std::snprintf(at, sizeof at, ":%d:%d: warning: ", label.loc.line, label.loc.column);
    warnings.push_back(scene.source_path + at + "labels[" + std::to_string(i) +
                       "] is not drawn: " + problem);
  }
  return warnings;
}
}  // namespace

std::vector<std::string> label_warnings(const Scene& scene, double time, int width, int height) {
  return warnings_for(scene, place_labels(scene, time, width, height), width, height);
}

std::vector<std::string> draw_labels(const Scene& scene, double time, Image& image) {
  const std::vector<LabelBox> boxes = place_labels(scene, time, image.width, image.height);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i].visible) continue;
    Label scaled = scene.labels[i];
    scaled.size = boxes[i].size;
    try {
      draw_label(scaled, boxes[i], image);
    } catch (const std::runtime_error& e) {
      throw label_error(scene, i, e.what());
    }
  }
  return warnings_for(scene, boxes, image.width, image.height);
}

}  // namespace quatray
