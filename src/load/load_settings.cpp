// Reading the scene-wide settings: output, camera, background, ambient, lights, animation.
#include <cmath>
#include <limits>

#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {
constexpr int kMaxImageSide = 32768;

/// A scene, untrusted, writes its images only below the current folder, its own folder
/// or a folder the user allowed; paths typed on the command line (-o) are the user's own.
std::string writable(Context& cx, const std::string& path, SourceLoc loc, const std::string& what) {
  const std::string refusal = cx.output_access.refusal(path);
  if (refusal.empty()) return path;
  cx.diag.error(loc, what + " " + in_quotes(path) +
                         " may not be written: it is outside the current folder and the folders "
                         "the scene may use (" +
                         refusal.substr(refusal.find('(') + 1));
  return "";
}
}  // namespace

void read_output(Context& cx) {
  OutputSettings& o = cx.scene.output;
  const std::vector<std::string> keys = {"width",  "height", "samples", "max_depth", "file",
                                         "frames", "alpha",  "time",    "lang",      "label_units"};
  cx.in.mapping("output", [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in output";
    if (key == "width") {
      if (auto v = cx.in.integer(what, 1, kMaxImageSide)) o.width = *v;
    } else if (key == "height") {
      if (auto v = cx.in.integer(what, 1, kMaxImageSide)) o.height = *v;
    } else if (key == "samples") {
      if (auto v = cx.in.integer(what, 1, 65536)) o.samples = *v;
    } else if (key == "max_depth") {
      if (auto v = cx.in.integer(what, 0, 64)) o.max_depth = *v;
    } else if (key == "file") {
      if (auto v = cx.in.string(what)) o.file = writable(cx, *v, loc, what);
    } else if (key == "frames") {
      o.frames_loc = cx.in.loc();
      if (auto v = cx.in.string(what)) o.frames = writable(cx, *v, loc, what);
    } else if (key == "alpha") {
      if (auto v = cx.in.boolean(what)) o.alpha = *v;
    } else if (key == "time") {
      if (auto v = cx.in.non_negative(what)) o.time = *v;
    } else if (key == "lang") {
      const SourceLoc at = cx.in.loc();
      if (auto v = cx.in.string(what)) {
        if (is_language_code(*v))
          o.lang = *v;
        else
          cx.diag.error(at, what + " must be a language code (" + kLanguageCodeForm + "), got " +
                                in_quotes(*v));
      }
    } else if (key == "label_units") {
      const SourceLoc at = cx.in.loc();
      if (auto v = cx.in.string(what)) {
        if (*v == "image" || *v == "output")
          o.labels_in_output_pixels = *v == "output";
        else
          cx.diag.error(at, what +
                                " must be image (pixels of the image made) or output "
                                "(pixels of the image output describes, scaled), got " +
                                in_quotes(*v));
      }
    } else {
      cx.in.unknown_key(key, loc, "output", keys);
    }
  });
}

namespace {
void check_camera(Context& cx) {
  Camera& c = cx.scene.camera;
  const Vec3 forward = c.look_at - c.position;
  if (glm::length(forward) == 0.0) {
    cx.diag.error(c.loc, "camera position and look_at are the same point");
  } else if (glm::length(glm::cross(forward, c.up)) <=
             1e-9 * glm::length(forward) * glm::length(c.up)) {
    cx.diag.error(c.loc, "camera up must not be zero or parallel to the viewing direction");
  }
}

bool is_node_name(const YamlEvent& e) {
  return e.kind == YamlEventKind::Scalar && !e.value.empty() && e.value[0] != '=';
}
}  // namespace

std::optional<Vec3> read_timed_vec3(Context& cx, const Phrase& what, const std::string& key,
                                    VectorExpressions& e) {
  TimeCapture times{key, true, 0, {}};
  auto v = cx.in.timed(&times, [&] { return cx.in.vec3(what); });
  if (v)
    for (int i = 0; i < 3; ++i) e[i] = times.expression_at(i);
  return v;
}

std::optional<double> read_timed_number(Context& cx, const Phrase& what, const std::string& key,
                                        int& e) {
  TimeCapture times{key, false, 0, {}};
  auto v = cx.in.timed(&times, [&] { return cx.in.number(what); });
  if (v) e = times.expression_at(0);
  return v;
}

void read_camera(Context& cx) {
  Camera& c = cx.scene.camera;
  c.loc = cx.in.loc();
  const std::vector<std::string> keys = {"position",   "look_at", "up",     "fov",
                                         "projection", "height",  "shutter"};
  const bool ok = cx.in.mapping("camera", [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in camera";
    if (key == "position") {
      if (auto v = read_timed_vec3(cx, what, "camera.position", c.position_expr)) c.position = *v;
    } else if (key == "look_at" && is_node_name(cx.in.peek())) {
      c.look_at_loc = cx.in.loc();
      c.look_at_node_name = *cx.in.string(what);
    } else if (key == "look_at") {
      if (auto v = read_timed_vec3(cx, what, "camera.look_at", c.look_at_expr)) c.look_at = *v;
    } else if (key == "up") {
      if (auto v = read_timed_vec3(cx, what, "camera.up", c.up_expr)) c.up = *v;
    } else if (key == "fov") {
      const SourceLoc at = cx.in.loc();
      if (auto v = read_timed_number(cx, what, "camera.fov", c.fov_expr)) {
        if (c.fov_expr >= 0 || (*v > 0 && *v < 180))
          c.fov_degrees = *v;
        else
          cx.diag.error(at, what + " must be between 0 and 180 degrees (exclusive)");
      }
    } else if (key == "projection") {
      if (auto v = cx.in.choice<Projection>(what, {{"perspective", Projection::Perspective},
                                                   {"orthographic", Projection::Orthographic}}))
        c.projection = *v;
    } else if (key == "height") {
      if (auto v = cx.in.positive(what)) c.height = *v;
    } else if (key == "shutter") {
      if (auto v = cx.in.non_negative(what)) c.shutter = *v;
    } else {
      cx.in.unknown_key(key, loc, "camera", keys);
    }
  });
  // A camera that moves is checked at each moment drawn (scene/moment.cpp).
  const bool moves = any_expression(c.position_expr) || any_expression(c.look_at_expr) ||
                     any_expression(c.up_expr) || !c.look_at_node_name.empty();
  if (ok && !moves) check_camera(cx);
}

void read_background(Context& cx) {
  Background& b = cx.scene.background;
  if (!cx.in.at_mapping()) {
    if (auto c = cx.in.color("background")) b.top = b.bottom = *c;
    return;
  }
  cx.in.mapping("background", [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in background";
    if (key == "top") {
      if (auto c = cx.in.color(what)) b.top = *c;
    } else if (key == "bottom") {
      if (auto c = cx.in.color(what)) b.bottom = *c;
    } else {
      cx.in.unknown_key(key, loc, "background", {"top", "bottom"});
    }
  });
}

void read_ambient(Context& cx) {
  if (cx.in.at_sequence()) {
    if (auto c = cx.in.color("ambient")) cx.scene.ambient = *c;
  } else if (auto v = cx.in.non_negative("ambient")) {
    cx.scene.ambient = Color(*v);
  }
}

namespace {
void read_light(Context& cx, std::size_t index) {
  Light light;
  light.loc = cx.in.loc();
  const std::string where = "lights[" + std::to_string(index) + "]";
  bool has_type = false, has_direction = false, has_position = false;
  SourceLoc direction_loc;
  const std::vector<std::string> keys = {"type",  "direction", "position",
                                         "color", "intensity", "shadows"};
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in " + where;
    if (key == "type") {
      if (auto v = cx.in.choice<LightType>(
              what, {{"directional", LightType::Directional}, {"point", LightType::Point}}))
        light.type = *v, has_type = true;
    } else if (key == "direction") {
      direction_loc = cx.in.loc();
      if (auto v = read_timed_vec3(cx, what, where + ".direction", light.direction_expr))
        light.direction = *v, has_direction = true;
    } else if (key == "position") {
      if (auto v = read_timed_vec3(cx, what, where + ".position", light.position_expr))
        light.position = *v, has_position = true;
    } else if (key == "color") {
      if (auto v = cx.in.color(what)) light.color = *v;
    } else if (key == "intensity") {
      const SourceLoc at = cx.in.loc();
      if (auto v = read_timed_number(cx, what, where + ".intensity", light.intensity_expr)) {
        if (*v < 0 && light.intensity_expr < 0)
          cx.diag.error(at, what + " must not be negative, got " + cx_number(*v));
        else
          light.intensity = *v;
      }
    } else if (key == "shadows") {
      if (auto v = cx.in.boolean(what)) light.shadows = *v;
    } else {
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  if (!ok) return;
  if (!has_type)
    light.type = has_position && !has_direction ? LightType::Point : LightType::Directional;
  if (light.type == LightType::Directional && has_position)
    cx.diag.error(light.loc,
                  where + " is directional and has no position (did you mean type: point?)");
  if (light.type == LightType::Point && has_direction)
    cx.diag.error(light.loc, where + " is a point light and has no direction");
  if (light.type == LightType::Directional && glm::length(light.direction) == 0.0 &&
      !any_expression(light.direction_expr))
    cx.diag.error(direction_loc, in_quotes("direction") + " in " + where + " must not be zero");
  cx.scene.lights.push_back(light);
}
}  // namespace

void read_lights(Context& cx) {
  cx.scene.lights.clear();
  cx.in.sequence("lights", [&](std::size_t i) { read_light(cx, i); });
}

void read_animation(Context& cx) {
  AnimationSettings& a = cx.scene.animation;
  SourceLoc duration_loc;
  cx.in.mapping("animation", [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in animation";
    if (key == "duration") {
      duration_loc = cx.in.loc();
      if (auto v = cx.in.positive(what)) a.duration = *v;
    } else if (key == "fps") {
      if (auto v = cx.in.positive(what)) a.fps = *v;
    } else {
      cx.in.unknown_key(key, loc, "animation", {"duration", "fps"});
    }
  });
  // Frames are counted in an int (frame numbers, patterns, GIFs).
  if (std::round(a.duration * a.fps) > std::numeric_limits<int>::max()) {
    cx.diag.error(duration_loc, in_quotes("duration") + " in animation at " + cx_number(a.fps) +
                                    " fps is more than " +
                                    std::to_string(std::numeric_limits<int>::max()) + " frames");
    a.duration = 0;
  }
}

void read_check(Context& cx) {
  CheckSettings& c = cx.scene.check;
  const std::vector<std::string> keys = {"width",     "height", "samples",
                                         "frames",    "fail",   "fail_percent",
                                         "hard_fail", "warn",   "warn_percent"};
  cx.in.mapping("check", [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in check";
    if (key == "width") {
      c.width = cx.in.integer(what, 1, kMaxImageSide);
    } else if (key == "height") {
      c.height = cx.in.integer(what, 1, kMaxImageSide);
    } else if (key == "samples") {
      c.samples = cx.in.integer(what, 1, 65536);
    } else if (key == "frames") {
      cx.in.sequence(what, [&](std::size_t i) {
        if (auto f = cx.in.integer(Phrase(what).element(i), 0, 100000000)) c.frames.push_back(*f);
      });
    } else if (key == "fail") {
      c.fail = cx.in.non_negative(what);
    } else if (key == "fail_percent") {
      c.fail_percent = cx.in.non_negative(what);
    } else if (key == "hard_fail") {
      c.hard_fail = cx.in.non_negative(what);
    } else if (key == "warn") {
      c.warn = cx.in.non_negative(what);
    } else if (key == "warn_percent") {
      c.warn_percent = cx.in.non_negative(what);
    } else {
      cx.in.unknown_key(key, loc, "check", keys);
    }
  });
}

}  // namespace quatray::loading
