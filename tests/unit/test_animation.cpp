// Animated scenes: reading "animate", and posing the hierarchy at a moment.
#include "loader_support.hpp"

using namespace quatray;
using test::load;
using test::near;
using test::same_rotation;

TEST_CASE("spin: R(t) = q(axis, speed · t) · R_rotate, about the parent's axis",
          "[animation][spin]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - name: top
    rotate: {axis: [1, 0, 0], angle: 90}
    animate: {spin: {axis: [0, 0, 2], speed: 45}}
)");
  const auto posed = pose(s, 2.0);
  const Quat expected =
      quat_from_axis_angle({0, 0, 1}, kPi / 2) * quat_from_axis_angle({1, 0, 0}, kPi / 2);
  CHECK(same_rotation(posed[0].local_rotation, expected));
  CHECK(same_rotation(pose(s, 0)[0].local_rotation, quat_from_axis_angle({1, 0, 0}, kPi / 2)));
}

TEST_CASE(
    "An orbit is a spinning parent with a translated child; the child's own spin keeps its place",
    "[animation][hierarchy]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - name: planet
    animate: {spin: {axis: [0, 1, 0], speed: 90}}
    children:
      - name: moon
        translate: [2, 0, 0]
        animate: {spin: {axis: [0, 1, 0], speed: 360}}
)");
  const auto posed = pose(s, 1.0);  // planet turned 90° about +Y: +X goes to −Z
  CHECK(near(Vec3(posed[1].world_from_local[3]), Vec3(0, 0, -2), 1e-12));
  CHECK(same_rotation(posed[1].world_rotation, quat_from_axis_angle({0, 1, 0}, kPi / 2 + 2 * kPi)));
  const auto later = pose(s, 2.0);
  CHECK(near(Vec3(later[1].world_from_local[3]), Vec3(-2, 0, 0), 1e-12));
}

TEST_CASE("keys: channels interpolate separately; unset channels keep the static value",
          "[animation][keys]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - name: n
    translate: [0, 5, 0]
    scale: 3
    animate:
      keys:
        - {time: 1, rotate: {axis: [0, 1, 0], angle: 0}, scale: 1}
        - {time: 3, rotate: {axis: [0, 1, 0], angle: 90}}
        - {time: 5, scale: [1, 2, 3]}
)");
  const PosedNode at2 = pose(s, 2.0)[0];
  CHECK(same_rotation(at2.local_rotation, quat_from_axis_angle({0, 1, 0}, kPi / 4)));
  CHECK(at2.local_translation == Vec3(0, 5, 0));                           // no key sets it
  CHECK(near(at2.local_scale, Vec3(1, 1.25, 1.5), 1e-12));                 // keys at 1 and 5
  CHECK(same_rotation(pose(s, 0.0)[0].local_rotation, Quat(1, 0, 0, 0)));  // first pose holds
  CHECK(near(pose(s, 9.0)[0].local_scale, Vec3(1, 2, 3)));                 // last pose holds
}

TEST_CASE("interpolation and ease are read; euler keys keep their written angles",
          "[animation][keys]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - animate:
      interpolation: euler
      ease: smooth
      keys:
        - {time: 0, rotate: {euler: [0, 0, 0]}}
        - {time: 1, rotate: {euler: [0, 0, 270]}}
)");
  const NodeMotion& m = s.motions[0];
  CHECK(m.interpolation == Interpolation::Euler);
  CHECK(m.ease == Ease::Smooth);
  REQUIRE(m.rotation_keys[1].euler_xyz.has_value());
  CHECK(m.rotation_keys[1].euler_xyz->z == Approx(radians_from_degrees(270)));
  // Halfway: 135° about Z as written, not the −45° a shortest path would take.
  CHECK(same_rotation(pose(s, 0.5)[0].local_rotation,
                      quat_from_axis_angle({0, 0, 1}, radians_from_degrees(135))));
}

TEST_CASE("matrix interpolation shrinks the object: the world transform follows the matrix",
          "[animation][matrix]") {
  const Scene s = load(R"(
camera: {}
nodes:
  - animate:
      interpolation: matrix
      keys:
        - {time: 0, rotate: {axis: [0, 1, 0], angle: 0}}
        - {time: 2, rotate: {axis: [0, 1, 0], angle: 180}}
)");
  const PosedNode mid = pose(s, 1.0)[0];
  CHECK(near(transform_vector(mid.world_from_local, {1, 0, 0}), Vec3(0.0), 1e-12));
  CHECK(glm::determinant(mid.parent_from_local_rotation) == Approx(0).margin(1e-12));
}

TEST_CASE("Bad animation input is a located error", "[animation][errors]") {
  const auto first = test::first_error;
  CHECK(first("camera: {}\nnodes:\n  - name: a\n    animate:\n      keys:\n        - {time: 2, "
              "rotate: {axis: [0, 1, 0], angle: 0}}\n        - {time: 1, rotate: {axis: [0, 1, 0], "
              "angle: 9}}\n") ==
        "test.yaml:7:18: error: key times must increase strictly: keys[1] in animate of node \"a\" "
        "has time 1 after 2");
  CHECK(first("camera: {}\nnodes:\n  - name: a\n    animate: {keys: []}\n") ==
        "test.yaml:4:21: error: keys in animate of node \"a\" is empty (give at least one key)");
  CHECK(first("camera: {}\nnodes:\n  - name: a\n    animate: {interpolation: slurp}\n") ==
        "test.yaml:4:30: error: \"interpolation\" in animate of node \"a\" must be one of slerp, "
        "squad, nlerp, step, euler, matrix, got \"slurp\" (did you mean \"slerp\"?)");
  CHECK(first("animation: {duration: 2, fps: 0}\ncamera: {}\nnodes: []\n") ==
        "test.yaml:1:31: error: \"fps\" in animation must be greater than 0, got 0");
  CHECK(
      first(
          "camera: {}\nnodes:\n  - name: a\n    animate: {spin: {axis: [0, 0, 0], speed: 5}}\n") ==
      "test.yaml:4:28: error: spin axis in spin in animate of node \"a\" is zero");
  CHECK(first("camera: {}\nnodes:\n  - name: a\n    animate: {keys: [{rotate: {axis: [0, 1, 0], "
              "angle: 5}}]}\n") ==
        "test.yaml:4:22: error: keys[0] in animate of node \"a\" needs a \"time\" (seconds)");
}

TEST_CASE("euler interpolation reaches every key, whatever order its angles were written in",
          "[animation][euler]") {
  // Only XYZ angles can be lerped as written; a key in another order is read off its
  // quaternion, so the path still arrives at the orientation the key names.
  const Scene s = load(R"(
camera: {}
nodes:
  - name: n
    animate:
      interpolation: euler
      keys:
        - {time: 0, rotate: {euler: [10, 20, 30]}}
        - {time: 1, rotate: {euler: [40, 50, 60], order: ZYX}}
        - {time: 2, rotate: {euler: [-20, 10, 80], order: YXZ}}
        - {time: 3, rotate: {euler: [5, 5, 5]}}
)");
  const std::pair<Vec3, EulerOrder> written[] = {{{10, 20, 30}, EulerOrder::XYZ},
                                                 {{40, 50, 60}, EulerOrder::ZYX},
                                                 {{-20, 10, 80}, EulerOrder::YXZ},
                                                 {{5, 5, 5}, EulerOrder::XYZ}};
  for (int k = 0; k < 4; ++k) {
    const Quat key = quat_from_euler(glm::radians(written[k].first), written[k].second);
    for (double side : {-1e-7, 0.0, 1e-7}) {
      INFO("key " << k << " side " << side);
      CHECK(same_rotation(pose(s, k + side)[0].local_rotation, key, 1e-5));
    }
  }
}

TEST_CASE("A posed node's matrix is its quaternion's, spin included: world = parent · T · R · S",
          "[animation][hierarchy]") {
  // Every interpolation but matrix turns the node by R(q) for the q it reports, and the
  // world transform is built from those matrices: both must tell the same story.
  const Scene s = load(R"(
camera: {}
nodes:
  - name: parent
    rotate: {axis: [1, 2, 0], angle: 50}
    scale: 2
    animate:
      spin: {axis: [0, 1, 1], speed: 70}
      keys:
        - {time: 0, rotate: {axis: [1, 0, 0], angle: 10}}
        - {time: 2, rotate: {axis: [0, 0, 1], angle: 120}}
    children:
      - name: child
        translate: [1, -2, 0.5]
        rotate: {euler: [20, 30, 40]}
        scale: 0.5
        animate: {spin: {axis: [1, 0, 0], speed: -45}}
)");
  for (double t : {0.0, 0.3, 1.1, 2.7}) {
    INFO("t = " << t);
    const auto posed = pose(s, t);
    for (const PosedNode& p : posed) {
      const Mat3 r = rotation_matrix(p.local_rotation);
      for (int c = 0; c < 3; ++c) CHECK(test::near(p.parent_from_local_rotation[c], r[c], 1e-12));
    }
    // Uniform scales: world linear part = R(q_parent q_child) · s_parent s_child.
    const Mat3 world = rotation_matrix(posed[1].world_rotation) * (2 * 0.5);
    for (int c = 0; c < 3; ++c)
      CHECK(test::near(Vec3(posed[1].world_from_local[c]), world[c], 1e-12));
    CHECK(test::same_rotation(posed[1].world_rotation,
                              posed[0].local_rotation * posed[1].local_rotation, 1e-12));
    // The child's origin: the parent's T · R · S applied to its translation.
    const Vec3 origin = posed[0].local_translation +
                        rotation_matrix(posed[0].local_rotation) * (2.0 * Vec3(1, -2, 0.5));
    CHECK(test::near(Vec3(posed[1].world_from_local[3]), origin, 1e-12));
  }
}
