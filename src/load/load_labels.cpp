// Reading `labels`: text drawn over the image. The markup and the font are checked
// later, by the overlay stage that knows Pango; here only the keys and their types.
#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {

/// A point in pixels whose components may be expressions of t (their indices to `e`).
std::optional<glm::dvec2> read_point(Context& cx, const std::string& what, const std::string& key,
                                     std::array<int, 2>& e) {
  TimeCapture times{key, true, 0, {}};
  Capturing capturing(cx.in, times);
  auto v = cx.in.numbers(what, 2);
  if (!v) return std::nullopt;
  e = {times.expression_at(0), times.expression_at(1)};
  return glm::dvec2((*v)[0], (*v)[1]);
}

void read_label(Context& cx, std::size_t index) {
  Label label;
  label.loc = cx.in.loc();
  const std::string where = "labels[" + std::to_string(index) + "]";
  bool has_text = false, has_at = false;
  SourceLoc at_loc;
  const std::vector<std::string> keys = {"text",  "at",   "anchor", "size",
                                         "color", "font", "offset", "align"};
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in " + where;
    if (key == "text") {
      label.text_loc = cx.in.loc();
      if (auto v = cx.in.string(what)) label.text = *v, has_text = true;
    } else if (key == "at") {
      at_loc = loc, has_at = true;  // even when bad: one error, not two
      if (auto v = read_point(cx, what, where + ".at", label.at_expr)) label.at = *v;
    } else if (key == "anchor") {
      label.anchor_loc = cx.in.loc();
      if (auto v = cx.in.string(what)) label.anchor = *v;
    } else if (key == "size") {
      TimeCapture times{where + ".size", false, 0, {}};
      Capturing capturing(cx.in, times);
      const SourceLoc at = cx.in.loc();
      if (auto v = cx.in.number(what)) {
        label.size_expr = times.expression_at(0);
        if (label.size_expr < 0 && !(*v > 0))
          cx.diag.error(at, what + " must be greater than 0, got " + cx_number(*v));
        else
          label.size = *v;
      }
    } else if (key == "color") {
      if (auto v = cx.in.color(what)) label.color = *v;
    } else if (key == "font") {
      label.font_loc = cx.in.loc();
      if (auto v = cx.in.string(what)) label.font = *v;
    } else if (key == "offset") {
      if (auto v = read_point(cx, what, where + ".offset", label.offset_expr)) label.offset = *v;
    } else if (key == "align") {
      if (auto v = cx.in.keyword(what, {"left", "center", "right"}))
        label.align = *v == "left"     ? LabelAlign::Left
                      : *v == "center" ? LabelAlign::Center
                                       : LabelAlign::Right;
    } else {
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  if (!ok) return;
  if (!has_text) cx.diag.error(label.loc, where + " has no " + in_quotes("text"));
  if (has_at && !label.anchor.empty())
    cx.diag.error(at_loc, where + " has both " + in_quotes("at") + " and " + in_quotes("anchor") +
                              " (give one)");
  if (!has_at && label.anchor.empty() && has_text)
    cx.diag.error(label.loc, where + " needs " + in_quotes("at") + " (a pixel position) or " +
                                 in_quotes("anchor") + " (a node name)");
  cx.scene.labels.push_back(std::move(label));
}

}  // namespace

void read_labels(Context& cx) {
  cx.scene.labels.clear();
  cx.in.sequence("labels", [&](std::size_t i) { read_label(cx, i); });
}

}  // namespace quatray::loading
