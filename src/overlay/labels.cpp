#include "overlay/labels.hpp"

#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "overlay/pango_text.hpp"
#include "overlay/text_colors.hpp"
#include "render/camera.hpp"
#include "render/srgb.hpp"
#include "scene/diagnostics.hpp"
#include "scene/located.hpp"
#include "scene/moment.hpp"
#include "scene/node_report.hpp"

namespace quatray {

using namespace pango_text;

namespace {

/// Pango measures in ints of 1/1024 pixel: far beyond any image, but a text size past
/// this would overflow them.
constexpr double kMaxLabelPixels = 100000;
/// Text is drawn in tiles no larger than this: Cairo refuses surfaces wider or taller
/// than 32767 pixels, and a tile this size is 4 MiB of ARGB32 and 12 MiB of colours.
constexpr int kTextTile = 1024;

/// The logical size of `text` at `size` pixels, in pixels.
glm::dvec2 text_size(const Label& label, const std::string& text, double size) {
  const auto [surface, cr] = make_canvas(1, 1);
  const Layout layout = make_layout(cr.get(), label, text, size);
  PangoRectangle logical;
  pango_layout_get_extents(layout.get(), nullptr, &logical);
  return {logical.width / double(PANGO_SCALE), logical.height / double(PANGO_SCALE)};
}

/// Text of coverage c and sRGB colour `text` (premultiplied by c) over a premultiplied
/// linear pixel, blended in sRGB.
void blend(glm::vec4& pixel, const glm::vec3& text, float c) {
  const float alpha = c + pixel.a * (1.0f - c);
  if (alpha <= 0.0f) return;
  for (int k = 0; k < 3; ++k) {
    const float under = pixel.a > 0.0f ? srgb_from_linear(pixel[k] / pixel.a) : 0.0f;
    const float over = (text[k] + under * pixel.a * (1.0f - c)) / alpha;
    pixel[k] = linear_from_srgb(over) * alpha;
  }
  pixel.a = alpha;
}

/// Draws `text` (the label's at the moment drawn) into the part of `image` it covers, at
/// box.size, tile by tile (so that no text, however large, needs a mask wider than Cairo
/// allows). Throws std::runtime_error with Cairo's words when Cairo fails.
void draw_label(const Label& label, const std::string& text, const LabelBox& box, Image& image) {
  // One layout: measured on a 1x1 surface first (the mask's size depends on it), then
  // moved to each tile's context.
  const auto [probe, probe_cr] = make_canvas(1, 1);
  const Layout layout = make_layout(probe_cr.get(), label, text, box.size);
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
  const ColorKeys keys(layout.get(),
                       glm::vec3(srgb_from_linear(static_cast<float>(label.color.r)),
                                 srgb_from_linear(static_cast<float>(label.color.g)),
                                 srgb_from_linear(static_cast<float>(label.color.b))));
  std::vector<glm::vec3> colors;
  for (int ty = y0; ty < y1; ty += kTextTile)
    for (int tx = x0; tx < x1; tx += kTextTile) {
      const int w = std::min(kTextTile, x1 - tx), h = std::min(kTextTile, y1 - ty);
      colors.assign(std::size_t(w) * h, glm::vec3(0.0f));
      std::vector<float> coverage;
      for (int pass = 0; pass < keys.passes(); ++pass) {
        const auto [surface, cr] = make_canvas(w, h, CAIRO_FORMAT_ARGB32);
        keys.key(layout.get(), cr.get(), pass);
        pango_cairo_update_layout(cr.get(), layout.get());
        cairo_move_to(cr.get(), origin_x - tx, origin_y - ty);
        pango_cairo_show_layout(cr.get(), layout.get());
        cairo_surface_flush(surface.get());
        if (auto problem = cairo_problem(surface.get(), cr.get()))
          throw std::runtime_error("Cairo cannot draw the text: " + *problem);
        const unsigned char* data = cairo_image_surface_get_data(surface.get());
        const int stride = cairo_image_surface_get_stride(surface.get());
        const bool first = coverage.empty();
        if (first) coverage.resize(colors.size());
        for (int j = 0; j < h; ++j) {
          const auto* row = reinterpret_cast<const std::uint32_t*>(data + j * stride);
          for (int i = 0; i < w; ++i) {
            const std::size_t at = std::size_t(j) * w + i;
            // Every pass draws the same shapes: the coverage is the same in each.
            if (first) coverage[at] = coverage_of(row[i]);
            if (row[i]) colors[at] += keys.mix(pass, row[i]);
          }
        }
      }
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          const std::size_t at = std::size_t(j) * w + i;
          if (coverage[at] > 0.0f) blend(image.at(tx + i, ty + j), colors[at], coverage[at]);
        }
    }
}

/// A problem with labels[index] as a scene error at the label.
SceneError label_error(const Scene& scene, std::size_t index, const std::string& problem) {
  return scene_error_at(scene, scene.labels[index].loc,
                        "labels[" + std::to_string(index) + "] cannot be drawn: " + problem);
}

}  // namespace

std::vector<LabelBox> place_labels(const Scene& scene, double time,
                                   const std::vector<PosedNode>& posed,
                                   const std::vector<std::string>& texts, int width, int height) {
  std::vector<LabelBox> boxes;
  if (scene.labels.empty()) return boxes;
  const CameraModel camera(camera_at(scene, time, posed), width, height);
  // Positions and sizes are pixels of the image made (the contract); with `label_units:
  // output`, pixels of the image the scene's `output` describes, scaled to this one.
  const glm::dvec2 scale =
      scene.output.labels_in_output_pixels
          ? glm::dvec2(double(width) / scene.output.width, double(height) / scene.output.height)
          : glm::dvec2(1.0);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    const Label label = label_at(scene, scene.labels[i], time);
    const double size = label.size * scale.y;
    if (!(size <= kMaxLabelPixels)) {
      char text[96];
      std::snprintf(text, sizeof text, "its size is %g pixels, more than %g", size,
                    kMaxLabelPixels);
      throw label_error(scene, i, text);
    }
    // Checked at t = 0 when the scene loaded; a value may still make bad markup later
    // (in an attribute), and Pango would then draw nothing.
    if (label.text_template.has_values())
      if (auto problem = markup_error(texts[i]))
        throw scene_error_at(scene, label.text_loc,
                             "bad markup in " + in_quotes("text") + " of labels[" +
                                 std::to_string(i) + "] with its values filled in: " + *problem);
    LabelBox box;
    glm::dvec2 point = label.at * scale;
    box.visible = true;
    if (label.anchor_node.node >= 0) {
      const auto projected = camera.project(world_origin(scene, posed, label.anchor_node, time));
      box.visible = projected.has_value();
      if (projected) point = *projected;
    }
    glm::dvec2 extent;
    try {
      extent = text_size(label, texts[i], size);
    } catch (const std::runtime_error& e) {
      throw label_error(scene, i, e.what());
    }
    point += label.offset * scale;
    if (label.align == LabelAlign::Center) point.x -= extent.x / 2;
    if (label.align == LabelAlign::Right) point.x -= extent.x;
    box.x = point.x, box.y = point.y, box.width = extent.x, box.height = extent.y;
    box.size = size;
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
    warnings.push_back(scene_warning_at(
        scene, label.loc, "labels[" + std::to_string(i) + "] is not drawn: " + problem));
  }
  return warnings;
}

}  // namespace

std::vector<std::string> label_warnings(const Scene& scene, double time,
                                        const std::vector<PosedNode>& posed,
                                        const std::vector<std::string>& texts, int width,
                                        int height) {
  return warnings_for(scene, place_labels(scene, time, posed, texts, width, height), width, height);
}

std::vector<std::string> draw_labels(const Scene& scene, double time,
                                     const std::vector<PosedNode>& posed,
                                     const std::vector<std::string>& texts, Image& image) {
  const std::vector<LabelBox> boxes =
      place_labels(scene, time, posed, texts, image.width, image.height);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i].visible) continue;
    try {
      draw_label(scene.labels[i], texts[i], boxes[i], image);
    } catch (const std::runtime_error& e) {
      throw label_error(scene, i, e.what());
    }
  }
  return warnings_for(scene, boxes, image.width, image.height);
}

}  // namespace quatray
