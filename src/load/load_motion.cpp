// Reading a node's "animate": spin, keys, interpolation and ease.

#include "load/loader_context.hpp"

namespace quatray::loading {

namespace {

std::optional<Spin> read_spin(Context& cx, const Phrase& where) {
  std::optional<Vec3> axis;
  std::optional<double> speed;
  SourceLoc axis_loc, speed_loc;  // given, even when bad: one error, not two
  const SourceLoc at = cx.in.loc();
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "axis") {
      axis_loc = cx.in.loc();
      axis = cx.in.vec3(what);
    } else if (key == "speed") {
      speed_loc = cx.in.loc();
      speed = cx.in.number(what);
    } else {
      cx.in.unknown_key(key, loc, where, {"axis", "speed"});
    }
  });
  if (!ok) return std::nullopt;
  if (!axis || !speed) {
    if (!axis && axis_loc.line == 0) cx.diag.error(at, where + " needs an \"axis\"");
    if (!speed && speed_loc.line == 0)
      cx.diag.error(at, where + " needs a \"speed\" (degrees per second)");
    return std::nullopt;
  }
  if (is_zero(*axis)) {
    cx.diag.error(axis_loc, "spin axis in " + where + " is zero");
    return std::nullopt;
  }
  return Spin{unit_vector(*axis), radians_from_degrees(*speed)};
}

/// One key: its time and whichever channels it sets.
void read_key(Context& cx, NodeMotion& motion, const Phrase& where,
              std::optional<double>& previous_time) {
  const SourceLoc at = cx.in.loc();
  std::optional<double> time;
  SourceLoc time_loc;
  std::optional<Quat> rotation;
  std::optional<Vec3> euler, translation, scale;
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "time") {
      time_loc = cx.in.loc();
      time = cx.in.number(what);
    } else if (key == "rotate") {
      rotation = read_rotation(cx, what, &euler);
    } else if (key == "translate") {
      translation = cx.in.vec3(what);
    } else if (key == "scale") {
      // A key may be zero-size (growing from nothing): between such keys the node is not
      // drawn where its scale is 0 (accel/instances.cpp).
      if (cx.in.at_sequence())
        scale = cx.in.vec3(what);
      else if (auto s = cx.in.number(what))
        scale = Vec3(*s);
    } else {
      cx.in.unknown_key(key, loc, where, {"time", "rotate", "translate", "scale"});
    }
  });
  if (!ok) return;
  if (!time) {
    if (time_loc.line == 0) cx.diag.error(at, where + " needs a \"time\" (seconds)");
    return;
  }
  if (previous_time && !(*time > *previous_time)) {
    cx.diag.error(time_loc, "key times must increase strictly: " + where + " has time " +
                                cx_number(*time) + " after " + cx_number(*previous_time));
  }
  previous_time = time;
  if (rotation) motion.rotation_keys.push_back({*time, *rotation, euler});
  if (translation) motion.translation_keys.push_back({*time, *translation});
  if (scale) motion.scale_keys.push_back({*time, *scale});
}

/// Where each rotation key was written, and its name in messages.
struct KeyPlace {
  SourceLoc loc;
  Phrase name;
};

void read_keys(Context& cx, NodeMotion& motion, const Phrase& where,
               std::vector<KeyPlace>& rotation_keys) {
  const SourceLoc at = cx.in.loc();
  std::optional<double> previous_time;
  std::size_t count = 0;
  const bool ok = cx.in.sequence("keys in " + where, [&](std::size_t i) {
    const SourceLoc key_loc = cx.in.loc();
    const std::size_t rotations_before = motion.rotation_keys.size();
    const Phrase name = "keys[" + std::to_string(i) + "] in " + where;
    read_key(cx, motion, name, previous_time);
    if (motion.rotation_keys.size() > rotations_before) rotation_keys.push_back({key_loc, name});
    count = i + 1;
  });
  if (ok && count == 0) cx.diag.error(at, "keys in " + where + " is empty (give at least one key)");
}

/// Without the shorter arc, a key whose rotation is the negation of the one before asks
/// for a turn by 360° about no axis in particular: slerp divides by sin 180° (0) and
/// nlerp passes through the zero quaternion. An error asking for a key between them.
void check_antipodal_keys(Context& cx, const NodeMotion& motion,
                          const std::vector<KeyPlace>& places) {
  if (motion.shorter_arc || motion.interpolation == Interpolation::Step ||
      motion.interpolation == Interpolation::Euler || motion.interpolation == Interpolation::Matrix)
    return;
  const auto& keys = motion.rotation_keys;
  for (std::size_t i = 1; i < keys.size() && i < places.size(); ++i)
    if (glm::dot(keys[i - 1].rotation, keys[i].rotation) < -1 + 1e-9)
      cx.diag.error(places[i].loc, places[i].name +
                                       " turns to the negation of the key before it (q and -q) "
                                       "and shorter_arc is false: the way between them is "
                                       "undefined (a whole turn about any axis); add a key "
                                       "between them");
}

}  // namespace

std::optional<int> read_motion(Context& cx, const Phrase& where) {
  NodeMotion motion;
  std::vector<KeyPlace> rotation_keys;
  const std::size_t errors_before = cx.diag.size();
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "spin") {
      motion.spin = read_spin(cx, "spin in " + where);
    } else if (key == "keys") {
      read_keys(cx, motion, where, rotation_keys);
    } else if (key == "interpolation") {
      using I = Interpolation;
      if (auto v = cx.in.choice<I>(what, {{"slerp", I::Slerp},
                                          {"squad", I::Squad},
                                          {"nlerp", I::Nlerp},
                                          {"step", I::Step},
                                          {"euler", I::Euler},
                                          {"matrix", I::Matrix}}))
        motion.interpolation = *v;
    } else if (key == "ease") {
      if (auto v = cx.in.choice<Ease>(what, {{"linear", Ease::Linear}, {"smooth", Ease::Smooth}}))
        motion.ease = *v;
    } else if (key == "shorter_arc") {
      if (auto v = cx.in.boolean(what)) motion.shorter_arc = *v;
    } else {
      cx.in.unknown_key(key, loc, where, {"spin", "keys", "interpolation", "ease", "shorter_arc"});
    }
  });
  if (ok) check_antipodal_keys(cx, motion, rotation_keys);
  if (!ok || cx.diag.size() != errors_before) return std::nullopt;
  cx.scene.motions.push_back(std::move(motion));
  return static_cast<int>(cx.scene.motions.size() - 1);
}

}  // namespace quatray::loading
