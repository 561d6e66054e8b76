#pragma once
// Internal to overlay/: the Pango and Cairo objects that drawing labels and checking
// them share (each owned by a unique_ptr), and the one way a label's text is laid out.

#include <pango/pangocairo.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "scene/scene.hpp"

namespace quatray::pango_text {

constexpr const char* kDefaultFont = "DejaVu Sans";

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Surface = std::unique_ptr<cairo_surface_t, Deleter<cairo_surface_t, cairo_surface_destroy>>;
using Cairo = std::unique_ptr<cairo_t, Deleter<cairo_t, cairo_destroy>>;
using FontDescription = std::unique_ptr<PangoFontDescription,
                                        Deleter<PangoFontDescription, pango_font_description_free>>;
inline void unref(PangoLayout* p) {
  g_object_unref(p);
}
using Layout = std::unique_ptr<PangoLayout, Deleter<PangoLayout, unref>>;

/// What Cairo says went wrong, or nothing (a failed surface or context does nothing and
/// returns no data, so every one is checked before it is used).
std::optional<std::string> cairo_problem(cairo_surface_t* surface, cairo_t* cr);

/// An image surface (A8 unless told) and a context on it; throws std::runtime_error when
/// Cairo cannot make them.
std::pair<Surface, Cairo> make_canvas(int width, int height,
                                      cairo_format_t format = CAIRO_FORMAT_A8);

/// The label's font family: its `font`, else kDefaultFont.
std::string family_of(const Label& label);

/// A Pango layout of `text` (the label's, at the moment drawn) on `cr` at `size` pixels,
/// with hinting off so that text lands where its metrics say at any size (and the same
/// way at every position).
Layout make_layout(cairo_t* cr, const Label& label, const std::string& text, double size);

/// Why `text` is not Pango markup (GLib's words), or nothing.
std::optional<std::string> markup_error(const std::string& text);

}  // namespace quatray::pango_text
