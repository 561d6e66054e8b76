#include "overlay/text_colors.hpp"

#include <algorithm>

namespace quatray::pango_text {

namespace {

bool is_color(const PangoAttribute* attribute) {
  switch (attribute->klass->type) {
    case PANGO_ATTR_FOREGROUND:
    case PANGO_ATTR_BACKGROUND:
    case PANGO_ATTR_UNDERLINE_COLOR:
    case PANGO_ATTR_STRIKETHROUGH_COLOR:
    case PANGO_ATTR_OVERLINE_COLOR:
      return true;
    default:
      return false;
  }
}

bool same(const PangoColor& a, const PangoColor& b) {
  return a.red == b.red && a.green == b.green && a.blue == b.blue;
}

/// Copies of the list's attributes, in its order (the caller frees them).
GSList* attributes_of(PangoAttrList* list) {
  return list ? pango_attr_list_get_attributes(list) : nullptr;
}

void free_attributes(GSList* attributes) {
  g_slist_free_full(attributes, reinterpret_cast<GDestroyNotify>(pango_attribute_destroy));
}

}  // namespace

ColorKeys::ColorKeys(PangoLayout* layout, const glm::vec3& own)
    : attributes_(pango_layout_get_attributes(layout)), colors_{own} {
  if (attributes_) pango_attr_list_ref(attributes_);
  GSList* attributes = attributes_of(attributes_);
  for (GSList* a = attributes; a; a = a->next) {
    const auto* attribute = static_cast<PangoAttribute*>(a->data);
    if (!is_color(attribute)) continue;
    const PangoColor& c = reinterpret_cast<const PangoAttrColor*>(attribute)->color;
    if (std::any_of(attribute_colors_.begin(), attribute_colors_.end(),
                    [&](const PangoColor& known) { return same(known, c); }))
      continue;
    attribute_colors_.push_back(c);
    colors_.emplace_back(c.red / 65535.0f, c.green / 65535.0f, c.blue / 65535.0f);
  }
  free_attributes(attributes);
}

ColorKeys::~ColorKeys() {
  if (attributes_) pango_attr_list_unref(attributes_);
}

void ColorKeys::key(PangoLayout* layout, cairo_t* cr, int pass) const {
  // Colour i is channel i % 3 in pass i / 3.
  const auto key_of = [pass](std::size_t i) {
    glm::dvec3 key(0.0);
    if (static_cast<int>(i / 3) == pass) key[i % 3] = 1.0;
    return key;
  };
  const glm::dvec3 own = key_of(0);
  cairo_set_source_rgb(cr, own.r, own.g, own.b);
  if (!attributes_) return;
  PangoAttrList* keyed = pango_attr_list_new();
  GSList* attributes = attributes_of(attributes_);
  for (GSList* a = attributes; a; a = a->next) {
    auto* attribute = static_cast<PangoAttribute*>(a->data);
    if (is_color(attribute)) {
      PangoColor& c = reinterpret_cast<PangoAttrColor*>(attribute)->color;
      const std::size_t i =
          1 + static_cast<std::size_t>(
                  std::find_if(attribute_colors_.begin(), attribute_colors_.end(),
                               [&](const PangoColor& known) { return same(known, c); }) -
                  attribute_colors_.begin());
      const glm::dvec3 k = key_of(i);
      c.red = static_cast<guint16>(k.r * 65535), c.green = static_cast<guint16>(k.g * 65535);
      c.blue = static_cast<guint16>(k.b * 65535);
    }
    pango_attr_list_insert(keyed, attribute);  // the list owns it now
    a->data = nullptr;
  }
  g_slist_free(attributes);
  pango_layout_set_attributes(layout, keyed);
  pango_attr_list_unref(keyed);
}

glm::vec3 ColorKeys::mix(int pass, std::uint32_t pixel) const {
  glm::vec3 sum(0.0f);
  for (int channel = 0; channel < 3; ++channel) {
    const std::size_t i = static_cast<std::size_t>(pass) * 3 + channel;
    if (i >= colors_.size()) break;
    // ARGB32 is a native 32-bit word: red in bits 16 to 23, green 8 to 15, blue 0 to 7.
    const float share = static_cast<float>((pixel >> (16 - 8 * channel)) & 0xff) / 255.0f;
    sum += colors_[i] * share;
  }
  return sum;
}

}  // namespace quatray::pango_text
