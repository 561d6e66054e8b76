#pragma once
// Labels: text drawn over a rendered image with Pango and Cairo (Unicode, and the
// markup <i>, <b>, <sub>, <sup>, ...), placed at a pixel or at a node's projected
// origin. A stage of its own between rendering and image output; it changes pixels,
// never files.

#include <string>
#include <vector>

#include "render/image.hpp"
#include "scene/diagnostics.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// Checks every label's markup and font before anything renders, adding what is wrong
/// to `diag` (the scene file's) as errors naming the label, like any other scene error:
/// the loader calls it (LoadOptions::check_labels), so they come with its own messages,
/// in file order. A label whose text shows values is checked only when `values_ready`
/// (no other error: the values need the scene posed).
void check_labels(const Scene& scene, Diagnostics& diag, bool values_ready);
/// The same for a scene already loaded (one made, not read: the glTF quick look, a
/// Python dict): throws SceneError with the messages.
void check_labels(const Scene& scene);

/// How many characters of `text`, in the label's font, no installed font has a glyph for
/// (Pango draws each as a box with its code inside).
int unknown_glyphs(const Label& label, const std::string& text);

/// A label's box on the image: the text's logical rectangle, in pixels.
struct LabelBox {
  double x = 0, y = 0, width = 0, height = 0;
  double size = 0;       ///< the em size drawn, in pixels (scaled with the image)
  bool visible = false;  ///< false: the anchor is behind the camera
};

/// Where each of the scene's labels lands in a width x height image at moment `time`:
/// `posed` is the scene posed then, `texts` the labels' texts then (scene/label_text.hpp,
/// label_texts).
std::vector<LabelBox> place_labels(const Scene& scene, double time,
                                   const std::vector<PosedNode>& posed,
                                   const std::vector<std::string>& texts, int width, int height);

/// Labels that would not show at that moment in a width x height image (behind the
/// camera, or wholly outside the image), one line each, compiler style:
/// "FILE:LINE:COL: warning: labels[2] ...".
std::vector<std::string> label_warnings(const Scene& scene, double time,
                                        const std::vector<PosedNode>& posed,
                                        const std::vector<std::string>& texts, int width,
                                        int height);

/// Draws the scene's labels at that moment over `image`: blended over the sRGB-encoded
/// pixels as a drawing program would, so text looks as its font intends; alpha becomes
/// text over image (a transparent background gets opaque text). Returns the warnings (as
/// label_warnings) for the labels it could not draw, from the same placement.
std::vector<std::string> draw_labels(const Scene& scene, double time,
                                     const std::vector<PosedNode>& posed,
                                     const std::vector<std::string>& texts, Image& image);

}  // namespace quatray
