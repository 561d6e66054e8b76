#pragma once
// Figures for slides: a PDF or SVG page the size of the image in pixels (1 px = 1 pt),
// holding the rendered picture (embedded losslessly) with the labels on top as vector
// glyphs, so text stays sharp when a LaTeX/beamer slide is zoomed; or the label layer
// alone on a transparent page, for a slide that puts its own picture under it.

#include <string>
#include <vector>

#include "render/image.hpp"
#include "scene/pose.hpp"

namespace quatray {

/// True for a file name that write_vector_page writes (.pdf, .svg; any case).
bool is_vector_page_path(const std::string& path);

/// Writes `path` (.pdf or .svg): `image` (nullptr: none, a transparent page) with the
/// scene's labels at `time` over it, placed exactly as draw_labels places them in a PNG
/// of the same size. `posed` and `texts` are the scene and its label texts at `time`.
/// Throws std::runtime_error with Cairo's words when Cairo fails, SceneError for a label
/// that cannot be drawn.
void write_vector_page(const std::string& path, const Scene& scene, double time,
                       const std::vector<PosedNode>& posed, const std::vector<std::string>& texts,
                       int width, int height, const Image* image);

}  // namespace quatray
