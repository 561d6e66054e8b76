#pragma once
// The scenes the label tests share between their in-process cases (tests/unit) and the
// cases that run the binary on them (tests/cli), with the helpers both read them by.
#include <sstream>
#include <string>
#include <vector>

#include "label_support.hpp"
#include "loader_support.hpp"

namespace quatray::test {

namespace label_values {

/// A parent turned 90° about x carrying a child turned 90° about y (world: 120° about
/// [1, 1, 1]), a node turned 90° about z, and three copies of a box.
inline const std::string kScene =
    "output: {width: 320, height: 180}\n"
    "camera: {position: [0, 0, 10]}\n"
    "nodes:\n"
    "  - name: parent\n"
    "    rotate: {axis: [1, 0, 0], angle: 90}\n"
    "    translate: [1, 0, 0]\n"
    "    children:\n"
    "      - {name: child, shape: box, translate: [0, 2, 0], rotate: {axis: [0, 1, 0], angle: "
    "90}}\n"
    "  - {name: turned, rotate: {axis: [0, 0, 1], angle: 90}}\n"
    "  - {name: boxes, shape: box, scatter: {count: 3, seed: 7, within: [[-1, -1, -1], [1, 1, "
    "1]]}}\n";
inline constexpr int kLabelsLine = 11;  // the line "labels:" takes after kScene

inline Scene with_labels(const std::string& labels) {
  return test::load(kScene + "labels:\n" + labels);
}

/// Every label's text at `time` (fps 24).
inline std::vector<std::string> texts_at(const Scene& scene, double time) {
  return label_texts(scene, pose(scene, time), time, 24);
}

/// The numbers of a "[a, b, c]" list (or several, "[[..], [..]]", or lines of them).
inline std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == '[' || c == ']' || c == ',' || c == '\n') c = ' ';
  std::istringstream in(cleaned);
  for (double x; in >> x;) out.push_back(x);
  return out;
}

}  // namespace label_values

namespace label_languages {

inline const std::string kScene =
    "camera: {position: [0, 0, 10]}\n"
    "nodes:\n"
    "  - {name: arm, rotate: {axis: [0, 0, 1], angle: 90}}\n";

inline const std::string kLabels =
    "labels:\n"
    "  - {text: {en: \"Rotation\", uk: \"Поворот {angle(arm):.0f}°\"}, at: [10, 10], size: 40}\n"
    "  - {text: \"q = {q(arm):.2f}\", at: [10, 80]}\n";

}  // namespace label_languages

}  // namespace quatray::test
