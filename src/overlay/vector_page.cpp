#include "overlay/vector_page.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "overlay/labels.hpp"
#include "overlay/pango_text.hpp"
#include "render/srgb.hpp"

namespace quatray {

using namespace pango_text;

namespace {

std::string extension_of(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::uint8_t byte_of(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

/// The picture as Cairo's premultiplied ARGB32, its colour sRGB-encoded as in the PNG.
Surface picture_of(const Image& image) {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (auto problem = cairo_problem(surface.get(), nullptr))
    throw std::runtime_error("Cairo cannot hold the picture: " + *problem);
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4& p = image.at(x, y);  // linear, premultiplied by coverage
      const std::uint8_t a = byte_of(p.a);
      std::uint32_t argb = std::uint32_t(a) << 24;
      for (int k = 0; k < 3; ++k) {
        const float unassociated = p.a > 0.0f ? p[k] / p.a : 0.0f;
        const std::uint8_t c = byte_of(srgb_from_linear(unassociated));
        argb |= std::uint32_t((c * a + 127) / 255) << (16 - 8 * k);
      }
      row[x] = argb;
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

void draw_text(cairo_t* cr, const Label& label, const std::string& text, const LabelBox& box) {
  const Layout layout = make_layout(cr, label, text, box.size);
  PangoRectangle logical;
  pango_layout_get_extents(layout.get(), nullptr, &logical);
  cairo_move_to(cr, box.x - logical.x / double(PANGO_SCALE),
                box.y - logical.y / double(PANGO_SCALE));
  cairo_set_source_rgb(cr, srgb_from_linear(static_cast<float>(label.color.r)),
                       srgb_from_linear(static_cast<float>(label.color.g)),
                       srgb_from_linear(static_cast<float>(label.color.b)));
  pango_cairo_show_layout(cr, layout.get());
}

}  // namespace

bool is_vector_page_path(const std::string& path) {
  const std::string ext = extension_of(path);
  return ext == "pdf" || ext == "svg";
}

void write_vector_page(const std::string& path, const Scene& scene, double time,
                       const std::vector<PosedNode>& posed, const std::vector<std::string>& texts,
                       int width, int height, const Image* image) {
  const std::vector<LabelBox> boxes = place_labels(scene, time, posed, texts, width, height);
  Surface page(extension_of(path) == "pdf" ? cairo_pdf_surface_create(path.c_str(), width, height)
                                           : cairo_svg_surface_create(path.c_str(), width, height));
  // SVG lengths in pixels, not points: a viewer then shows it at the PNG's size.
  if (extension_of(path) == "svg")
    cairo_svg_surface_set_document_unit(page.get(), CAIRO_SVG_UNIT_PX);
  Cairo cr(cairo_create(page.get()));
  if (auto problem = cairo_problem(page.get(), cr.get()))
    throw std::runtime_error("Cairo cannot write " + path + ": " + *problem);
  if (image) {
    const Surface picture = picture_of(*image);
    cairo_set_source_surface(cr.get(), picture.get(), 0, 0);
    // Pixels as pixels: a viewer scaling the page up shows them, not a blur of them.
    cairo_pattern_set_filter(cairo_get_source(cr.get()), CAIRO_FILTER_NEAREST);
    cairo_paint(cr.get());
  }
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].visible) draw_text(cr.get(), scene.labels[i], texts[i], boxes[i]);
  cairo_show_page(cr.get());
  cr.reset();
  cairo_surface_finish(page.get());
  if (auto problem = cairo_problem(page.get(), nullptr))
    throw std::runtime_error("Cairo cannot write " + path + ": " + *problem);
}

}  // namespace quatray
