#include "overlay/pango_text.hpp"

#include <stdexcept>

namespace quatray::pango_text {

std::optional<std::string> cairo_problem(cairo_surface_t* surface, cairo_t* cr) {
  cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS && cr) status = cairo_status(cr);
  if (status == CAIRO_STATUS_SUCCESS) return std::nullopt;
  return std::string(cairo_status_to_string(status));
}

std::pair<Surface, Cairo> make_canvas(int width, int height, cairo_format_t format) {
  Surface surface(cairo_image_surface_create(format, width, height));
  Cairo cr(cairo_create(surface.get()));
  if (auto problem = cairo_problem(surface.get(), cr.get()))
    throw std::runtime_error("Cairo cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " surface: " + *problem);
  return {std::move(surface), std::move(cr)};
}

std::string family_of(const Label& label) {
  return label.font.empty() ? kDefaultFont : label.font;
}

Layout make_layout(cairo_t* cr, const Label& label, const std::string& text, double size) {
  Layout layout(pango_cairo_create_layout(cr));
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  pango_cairo_context_set_font_options(pango_layout_get_context(layout.get()), options);
  cairo_font_options_destroy(options);
  FontDescription font(pango_font_description_new());
  pango_font_description_set_family(font.get(), family_of(label).c_str());
  pango_font_description_set_absolute_size(font.get(), size * PANGO_SCALE);
  pango_layout_set_font_description(layout.get(), font.get());
  pango_layout_set_markup(layout.get(), text.c_str(), -1);
  // Lines of a several-line label line up the way the label does.
  pango_layout_set_alignment(layout.get(), label.align == LabelAlign::Center  ? PANGO_ALIGN_CENTER
                                           : label.align == LabelAlign::Right ? PANGO_ALIGN_RIGHT
                                                                              : PANGO_ALIGN_LEFT);
  return layout;
}

std::optional<std::string> markup_error(const std::string& text) {
  GError* error = nullptr;
  if (pango_parse_markup(text.c_str(), -1, 0, nullptr, nullptr, nullptr, &error))
    return std::nullopt;
  // GLib's message without its "Error on line 1 char 16: " (counted in the markup Pango
  // wraps the text in, not in the scene file).
  std::string message = error ? error->message : "unknown error";
  g_clear_error(&error);
  const std::size_t colon = message.find(": ");
  if (message.rfind("Error on line ", 0) == 0 && colon != std::string::npos)
    message.erase(0, colon + 2);
  return message;
}

}  // namespace quatray::pango_text
