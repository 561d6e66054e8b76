#pragma once
// Labels at a moment for tests without the scene posed at hand: posed here, values
// filled in at the scene's own fps (what a front end does with its posed instances).
#include "overlay/labels.hpp"
#include "scene/label_text.hpp"

namespace quatray::test {

inline std::vector<std::string> label_texts_at(const Scene& scene, double time) {
  return label_texts(scene, pose(scene, time), time, scene.animation.fps);
}

inline std::vector<LabelBox> place_labels(const Scene& scene, double time, int width, int height) {
  return quatray::place_labels(scene, time, pose(scene, time), label_texts_at(scene, time), width,
                               height);
}

inline std::vector<std::string> label_warnings(const Scene& scene, double time, int width,
                                               int height) {
  return quatray::label_warnings(scene, time, pose(scene, time), label_texts_at(scene, time), width,
                                 height);
}

inline std::vector<std::string> draw_labels(const Scene& scene, double time, Image& image) {
  return quatray::draw_labels(scene, time, pose(scene, time), label_texts_at(scene, time), image);
}

}  // namespace quatray::test
