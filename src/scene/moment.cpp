#include "scene/moment.hpp"

#include <cmath>
#include <cstdio>

#include "scene/diagnostics.hpp"
#include "scene/node_report.hpp"

namespace quatray {

namespace {

std::string moment_text(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %g", t);
  return buf;
}

/// True when the camera moves with time (expressions of t, or a node it follows).
bool camera_is_animated(const Scene& scene) {
  const Camera& c = scene.camera;
  return any_expression(c.position_expr) || any_expression(c.look_at_expr) ||
         any_expression(c.up_expr) || c.fov_expr >= 0 || c.look_at_node.node >= 0;
}

}  // namespace

Moment::Moment(const Scene& scene, double time)
    : scene_(scene), slots_(expression_slots(scene.params, scene.animation.fps, time)) {}

double Moment::value(int expression, double loaded) const {
  if (expression < 0) return loaded;
  const SceneExpression& e = scene_.expressions[expression];
  const double v = e.program.evaluate(slots_.data());
  if (!std::isfinite(v))
    throw scene_error_at(
        scene_, e.loc,
        in_quotes(e.text) + " of " + e.key + " is not finite at " + moment_text(time()));
  return v;
}

Vec3 Moment::vector(const Vec3& loaded, const VectorExpressions& expressions) const {
  return Vec3(value(expressions[0], loaded.x), value(expressions[1], loaded.y),
              value(expressions[2], loaded.z));
}

Quat Moment::step_rotation(const RotationStep& step) const {
  std::vector<double> n;
  n.reserve(step.numbers.size());
  for (const AnimatedNumber& x : step.numbers) n.push_back(value(x));
  auto fail = [&](const std::string& problem) {
    return scene_error_at(scene_, step.loc,
                          step.key + " " + problem + " at " + moment_text(time()));
  };
  switch (step.form) {
    case RotationStep::Form::AxisAngle: {
      const Vec3 axis(n[0], n[1], n[2]);
      if (is_zero(axis)) throw fail("has a zero axis");
      return quat_from_axis_angle(axis, radians_from_degrees(n[3]));
    }
    case RotationStep::Form::Quaternion: {
      const Quat q = quat_wxyz(n[0], n[1], n[2], n[3]);
      if (is_zero(q)) throw fail("is a zero quaternion");
      return unit_quaternion(q);
    }
    case RotationStep::Form::Euler:
      return quat_from_euler(glm::radians(Vec3(n[0], n[1], n[2])), step.order);
    case RotationStep::Form::Matrix: {
      const Mat3 m = mat3_from_rows({{{n[0], n[1], n[2]}, {n[3], n[4], n[5]}, {n[6], n[7], n[8]}}});
      if (auto problem = rotation_matrix_problem(m))
        throw fail("is not a rotation (" + std::string(*problem) + ")");
      return quat_from_rotation_matrix(m);
    }
  }
  return Quat(1, 0, 0, 0);
}

Quat Moment::rotation(const std::vector<RotationStep>& steps) const {
  Quat composed(1, 0, 0, 0);
  for (const RotationStep& step : steps) composed = then(composed, step_rotation(step));
  return composed;
}

Camera camera_at(const Scene& scene, double time, const std::vector<PosedNode>& posed) {
  Camera c = scene.camera;
  if (!camera_is_animated(scene)) return c;
  const Moment now(scene, time);
  c.position = now.vector(c.position, c.position_expr);
  c.look_at = now.vector(c.look_at, c.look_at_expr);
  c.up = now.vector(c.up, c.up_expr);
  c.fov_degrees = now.value(c.fov_expr, c.fov_degrees);
  if (c.look_at_node.node >= 0 && c.look_at_node.node < static_cast<int>(posed.size()))
    c.look_at = world_origin(scene, posed, c.look_at_node, time);
  if (c.fov_expr >= 0 && !(c.fov_degrees > 0 && c.fov_degrees < 180))
    throw scene_error_at(scene, scene.expressions[c.fov_expr].loc,
                         "camera.fov must be between 0 and 180 degrees (exclusive), got " +
                             std::to_string(c.fov_degrees) + " at " + moment_text(time));
  const Vec3 forward = c.look_at - c.position;
  if (glm::length(forward) == 0.0)
    throw scene_error_at(scene, c.loc,
                         "the camera's position and look_at meet at " + moment_text(time));
  if (glm::length(glm::cross(forward, c.up)) <= 1e-9 * glm::length(forward) * glm::length(c.up))
    throw scene_error_at(
        scene, c.loc,
        "the camera's up is zero or along its view direction at " + moment_text(time));
  return c;
}

std::vector<Light> lights_at(const Scene& scene, double time) {
  std::vector<Light> lights = scene.lights;
  const Moment now(scene, time);
  for (Light& l : lights) {
    l.direction = now.vector(l.direction, l.direction_expr);
    l.position = now.vector(l.position, l.position_expr);
    l.intensity = now.value(l.intensity_expr, l.intensity);
    if (l.intensity < 0)
      throw scene_error_at(
          scene, scene.expressions[l.intensity_expr].loc,
          scene.expressions[l.intensity_expr].key + " is negative at " + moment_text(time));
    if (is_zero(l.direction) && any_expression(l.direction_expr))
      throw scene_error_at(scene, l.loc, "the light's direction is zero at " + moment_text(time));
  }
  return lights;
}

Label label_at(const Scene& scene, const Label& label, double time) {
  Label l = label;
  if (l.at_expr[0] < 0 && l.at_expr[1] < 0 && l.offset_expr[0] < 0 && l.offset_expr[1] < 0 &&
      l.size_expr < 0)
    return l;
  const Moment now(scene, time);
  l.at = {now.value(l.at_expr[0], l.at.x), now.value(l.at_expr[1], l.at.y)};
  l.offset = {now.value(l.offset_expr[0], l.offset.x), now.value(l.offset_expr[1], l.offset.y)};
  l.size = now.value(l.size_expr, l.size);
  if (!(l.size > 0))
    throw scene_error_at(
        scene, scene.expressions[l.size_expr].loc,
        scene.expressions[l.size_expr].key + " is not above 0 at " + moment_text(time));
  return l;
}

double shutter_seconds(const Scene& scene, double fps) {
  return scene.camera.shutter > 0 ? scene.camera.shutter / fps : 0.0;
}

}  // namespace quatray
