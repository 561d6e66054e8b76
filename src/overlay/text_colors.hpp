#pragma once
// Internal to overlay/: a label drawn into an image in all its colours (its own, and
// those its markup gives: <span foreground=...>, background, underline, ...) without
// losing their precision. Cairo's ARGB32 pixels keep a colour at 8 bits, premultiplied;
// so each colour is drawn as a key instead (pure red, green or blue, three colours a
// pass), whose channel is then exactly that colour's coverage, and the true colours are
// mixed back in floats. A label of one colour is one pass and draws exactly as a
// coverage mask would.

#include <pango/pangocairo.h>

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace quatray::pango_text {

class ColorKeys {
 public:
  /// The colours `layout` (with its markup set) draws with: `own` (the label's colour,
  /// sRGB-encoded) first, then each distinct colour of its attributes.
  ColorKeys(PangoLayout* layout, const glm::vec3& own);
  ~ColorKeys();
  ColorKeys(const ColorKeys&) = delete;
  ColorKeys& operator=(const ColorKeys&) = delete;

  int passes() const { return (static_cast<int>(colors_.size()) + 2) / 3; }

  /// Gives the layout, and `cr`'s source (the colour of text no attribute colours), the
  /// keys of pass `pass`: its three colours red, green and blue, every other black.
  void key(PangoLayout* layout, cairo_t* cr, int pass) const;

  /// The text's sRGB colour, premultiplied by its coverage, that an ARGB32 pixel drawn in
  /// pass `pass` holds (its share of the colours).
  glm::vec3 mix(int pass, std::uint32_t pixel) const;

 private:
  PangoAttrList* attributes_;  ///< the layout's own, before any keys (may be null)
  std::vector<glm::vec3> colors_;
  std::vector<PangoColor> attribute_colors_;  ///< colors_[1...] as Pango holds them
};

/// The premultiplied coverage (0 to 1) of an ARGB32 pixel.
inline float coverage_of(std::uint32_t pixel) {
  return static_cast<float>(pixel >> 24) / 255.0f;
}

}  // namespace quatray::pango_text
