// Many instances: scatter generated exactly as the format specifies, uniform random
// rotations, instances from CSV files, and their errors.
#include <algorithm>

#include "loader_support.hpp"
#include "render_support.hpp"
#include "scene/copies.hpp"
#include "scene/scatter.hpp"

using namespace quatray;
using test::load;

TEST_CASE("SplitMix64 is the reference generator", "[many][scatter]") {
  SplitMix64 rng(0);
  CHECK(rng.next() == 0xe220a8397b1dcdafull);
  CHECK(rng.next() == 0x6e789e6aa1b965f4ull);
  CHECK(rng.next() == 0x06c45d188009454full);
  SplitMix64 u(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    REQUIRE(x >= 0);
    REQUIRE(x < 1);
  }
}

TEST_CASE("A seed's instances are stable (values from an independent implementation)",
          "[many][scatter]") {
  // Computed from the format's text by a separate Python script: seed 42, within
  // [[-3,-1,-1],[3,1,1]], scale [0.3, 0.6], spin.
  const Scene s = load(
      "camera: {}\nnodes:\n  - name: cloud\n    shape: torus\n"
      "    scatter: {count: 3, seed: 42, within: [[-3, -1, -1], [3, 1, 1]], scale: [0.3, 0.6], "
      "spin: 45}\n");
  REQUIRE(s.instance_sets.size() == 1);
  const InstanceSet& set = s.instance_sets[0];
  REQUIRE(set.size() == 3);
  const double expected[3][11] = {{1.449389, -0.680179, -0.442798, 0.191671, 0.786811, -0.432114,
                                   0.396822, 0.365522, -0.427860, 0.674846, 0.601264},
                                  {0.710892, -0.590196, -0.014022, -0.087487, -0.692062, -0.617101,
                                   -0.364119, 0.361031, -0.609171, 0.017234, -0.792852},
                                  {-2.439434, 0.377893, 0.914650, -0.565009, -0.779558, -0.184798,
                                   -0.197239, 0.322248, -0.045115, -0.894460, -0.444865}};
  for (int k = 0; k < 3; ++k) {
    INFO("instance " << k);
    const double* e = expected[k];
    for (int c = 0; c < 3; ++c) CHECK(set.positions[k][c] == Approx(e[c]).margin(1e-6));
    CHECK(set.rotations[k].w == Approx(e[3]).margin(1e-6));
    CHECK(set.rotations[k].x == Approx(e[4]).margin(1e-6));
    CHECK(set.rotations[k].y == Approx(e[5]).margin(1e-6));
    CHECK(set.rotations[k].z == Approx(e[6]).margin(1e-6));
    CHECK(set.scales[k] == Approx(e[7]).margin(1e-6));
    for (int c = 0; c < 3; ++c) CHECK(set.spin_axes[k][c] == Approx(e[8 + c]).margin(1e-6));
  }
}

TEST_CASE("A seed may be an expression of the parameters, exactly a whole number",
          "[many][scatter][params]") {
  const std::string scatter = "camera: {}\nnodes:\n  - {name: c, shape: box, scatter: {count: 2, ";
  const Scene computed =
      load("params: {k: 7}\n" + scatter + "seed: \"=6*k\", within: [[0, 0, 0], [1, 1, 1]]}}\n");
  const Scene written = load(scatter + "seed: 42, within: [[0, 0, 0], [1, 1, 1]]}}\n");
  CHECK(computed.instance_sets[0].rotations == written.instance_sets[0].rotations);
  CHECK_THAT(test::first_error(scatter + "seed: \"=0.5\", within: [[0, 0, 0], [1, 1, 1]]}}\n"),
             Catch::Contains("must be a whole number from 0 to 2^53 when computed, got 0.5"));
  CHECK(test::first_error(scatter + "seed: \"=2^60\", within: [[0, 0, 0], [1, 1, 1]]}}\n") ==
        "test.yaml:3:53: error: \"seed\" in scatter in node \"c\" must be a whole number from 0 to "
        "2^53 when computed, got 1.15292e+18 from \"=2^60\"");
}

TEST_CASE("All nine numbers are drawn whatever the options: positions never change",
          "[many][scatter]") {
  ScatterSpec a;
  a.count = 50, a.seed = 9, a.low = Vec3(-1), a.high = Vec3(1);
  ScatterSpec b = a;
  b.orientation = ScatterSpec::Orientation::Fixed, b.scale_min = 0.5, b.scale_max = 2,
  b.spin_degrees_per_second = 30;
  const InstanceSet sa = scatter_instances(a), sb = scatter_instances(b);
  for (int k = 0; k < 50; ++k) REQUIRE(sa.positions[k] == sb.positions[k]);
  CHECK(sb.rotations[7] == glm::quat(1, 0, 0, 0));  // fixed: the node's own orientation
  CHECK(sa.scales.empty());
  CHECK(sa.spin_axes.empty());
}

namespace {
/// x rounded to single precision and back, through memory the compiler cannot skip.
double single(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}
Vec3 single(const Vec3& v) {
  return {single(v.x), single(v.y), single(v.z)};
}
Quat single(const Quat& q) {
  return quat_wxyz(single(q.w), single(q.x), single(q.y), single(q.z));
}
}  // namespace

TEST_CASE("A scattered copy drawn on its own is the one drawn in turn, and renders as stored",
          "[many][scatter]") {
  ScatterSpec spec;
  spec.count = 200, spec.seed = ~0ull, spec.low = Vec3(-1e5, 0, 3), spec.high = Vec3(1e5, 1, 4);
  spec.scale_min = 0.5, spec.scale_max = 2, spec.spin_degrees_per_second = 30;
  const InstanceSet set = scatter_instances(spec);
  REQUIRE(set.scatter.has_value());
  SplitMix64 rng(spec.seed);  // the state wraps past 2^64 on the way
  for (std::size_t k = 0; k < 200; ++k) {
    double u[9];
    for (double& x : u) x = rng.uniform();
    const ScatterCopy c = scatter_copy(spec, k);
    REQUIRE(c.position.x == -1e5 + u[0] * 2e5);
    REQUIRE(c.rotation == shoemake_quaternion(u[3], u[4], u[5]));
    REQUIRE(c.scale == 0.5 + u[6] * 1.5);
    // Rendering keeps the copy rounded to single precision; explain reads the double.
    const CopyPose exact = exact_copy(set, k), rendered = rendered_copy(set, k);
    REQUIRE(exact.position == c.position);
    REQUIRE(exact.spin_axis == c.spin_axis);
    // Rounded through volatile floats: GCC 12.2 at -O3 may drop the rounding of an
    // inline double -> float -> double (scene/copies.cpp).
    const bool same_position = rendered.position == single(c.position);
    const bool same_rotation = rendered.rotation == single(c.rotation);
    const bool same_axis = rendered.spin_axis == single(c.spin_axis);
    CHECK(same_position);
    CHECK(same_rotation);
    CHECK(same_axis);
    CHECK(rendered.scale == single(c.scale));
  }
}

TEST_CASE("Scattered orientations are uniform over all rotations", "[many][scatter][property]") {
  ScatterSpec spec;
  spec.count = 200000, spec.seed = 2026, spec.low = Vec3(0), spec.high = Vec3(1);
  const InstanceSet set = scatter_instances(spec);
  // The mean of R·e over uniform rotations is 0 for every axis e.
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 e(0.0), mean(0.0);
    e[axis] = 1;
    for (const auto& q : set.rotations) mean += Quat(q) * e;
    mean /= static_cast<double>(set.size());
    INFO("axis " << axis);
    CHECK(glm::length(mean) < 0.006);  // 3σ for 200 000 samples is about 0.004 per component
  }
  // The rotation angle θ has CDF (θ − sin θ)/π: Kolmogorov-Smirnov distance.
  std::vector<double> angles;
  for (const auto& q : set.rotations) angles.push_back(axis_angle(canonical(Quat(q))).radians);
  std::sort(angles.begin(), angles.end());
  double ks = 0;
  const double n = static_cast<double>(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double cdf = (angles[i] - std::sin(angles[i])) / kPi;
    ks = std::max({ks, std::abs(cdf - i / n), std::abs(cdf - (i + 1) / n)});
  }
  CHECK(ks < 1.63 / std::sqrt(n));  // the 1 % critical value
  for (const auto& q : set.rotations) REQUIRE(glm::length(q) == Approx(1).margin(1e-6));
}

TEST_CASE("orientation: euler draws naive Euler angles, which crowd the poles",
          "[many][scatter][property]") {
  ScatterSpec spec;
  spec.count = 40000, spec.seed = 5;
  spec.orientation = ScatterSpec::Orientation::Euler, spec.euler_order = EulerOrder::YXZ;
  const InstanceSet set = scatter_instances(spec);
  // The same three draws as Shoemake's, as angles: copy 0 checked against them.
  SplitMix64 rng(5);
  for (int i = 0; i < 3; ++i) rng.uniform();
  const double a = rng.uniform(), b = rng.uniform(), c = rng.uniform();
  CHECK(test::same_rotation(Quat(set.rotations[0]),
                            quat_from_euler(2 * kPi * Vec3(a, b, c), EulerOrder::YXZ), 1e-6));
  // An arrow along +y, turned first about y, then x, then z, ends at z = sin(angle x):
  // uniform angles put twice the uniform share within 0.2 of the poles z = ±1.
  int polar = 0;
  for (const glm::quat& q : set.rotations) polar += std::abs((q * glm::vec3(0, 1, 0)).z) > 0.8f;
  CHECK(polar / double(set.size()) == Approx(0.41).margin(0.02));  // uniform would give 0.2
}

TEST_CASE("Scatter copies are named <node>[k], posed in the node's frame, and render",
          "[many][scatter]") {
  const std::string yaml =
      "output: {width: 64, height: 64, samples: 1, alpha: true}\n"
      "camera: {position: [0, 0, 10], projection: orthographic, height: 8}\n"
      "nodes:\n  - {name: grid, shape: sphere, translate: [1, 0, 0], scale: 0.5,\n"
      "     scatter: {count: 20, seed: 1, within: [[-4, -4, 0], [4, 4, 0]], orientation: fixed}}\n";
  const Scene s = load(yaml);
  const InstanceSet& set = s.instance_sets[0];
  const auto posed = pose(s, 0);
  const Mat4 world = posed[0].world_from_local * node_from_copy(set, 3, 0);
  CHECK(test::near(Vec3(world[3]), Vec3(1 + 0.5 * set.positions[3].x, 0.5 * set.positions[3].y, 0),
                   1e-6));
  Device device;
  InstancedScene instances(device, s);
  CHECK(instances.instance_count() == 20);
  const Image image = test::render_scene(yaml);
  const glm::vec3 p = glm::vec3(world[3]);
  CHECK(test::covered(image, static_cast<int>((p.x + 4) / 8 * 64),
                      static_cast<int>((4 - p.y) / 8 * 64)));
}

TEST_CASE("instances: CSV rows with and without a scale column", "[many][csv]") {
  test::TempDir dir;
  dir.write("a.csv", "x,y,z,qw,qx,qy,qz\n1,2,3,1,0,0,0\n\n0,0,0,0,0,0,2\n");
  dir.write("b.csv", "x, y, z, qw, qx, qy, qz, s\n0,0,0,1,0,0,0,2.5\n");
  const std::string scene = dir.write("s.yaml",
                                      "camera: {}\nnodes:\n  - {shape: box, instances: {file: "
                                      "a.csv}}\n  - {shape: box, instances: {file: b.csv}}\n");
  const Scene s = load_scene(scene);
  REQUIRE(s.instance_sets.size() == 2);
  CHECK(s.instance_sets[0].size() == 2);
  CHECK(s.instance_sets[0].csv_positions[0] == Vec3(1, 2, 3));
  CHECK(s.instance_sets[0].csv_rotations[1] == Quat(0, 0, 0, 1));  // normalised
  CHECK(s.instance_sets[0].csv_scales.empty());
  CHECK(s.instance_sets[1].csv_scales == std::vector<double>{2.5});
}

TEST_CASE("instances: rendering uses each CSV value rounded to single precision", "[many][csv]") {
  test::TempDir dir;
  dir.write("c.csv",
            "x,y,z,qw,qx,qy,qz,s\n123456.789,-0.1,98765.4321,0.123456789012345678,"
            "0.9876543210987654,-0.3333333333333333,0.7071067811865476,1.1\n"
            "1.0057624578475952,-1.737884521484375,-2.920992136001587,0.0511837478210691,"
            "0.6755596868924393,-0.5033515249761651,0.5363176071218877,0.25936725\n");
  const Scene s = load_scene(
      dir.write("s.yaml", "camera: {}\nnodes: [{shape: box, instances: {file: c.csv}}]\n"));
  const InstanceSet& set = s.instance_sets.at(0);
  REQUIRE(set.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const CopyPose exact = exact_copy(set, k), rendered = rendered_copy(set, k);
    CHECK(exact.position == set.csv_positions[k]);
    CHECK(exact.rotation == set.csv_rotations[k]);
    const bool same_position = rendered.position == single(exact.position);
    const bool same_rotation = rendered.rotation == single(exact.rotation);
    CHECK(same_position);
    CHECK(same_rotation);
    CHECK(rendered.scale == single(exact.scale));
  }
  CHECK(rendered_copy(set, 0).position.x == static_cast<double>(123456.789f));
}

TEST_CASE("CSV errors name the file, line and column", "[many][csv][errors]") {
  test::TempDir dir;
  auto first_error = [&](const std::string& csv) {
    dir.write("i.csv", csv);
    const std::string scene =
        dir.write("s.yaml", "camera: {}\nnodes:\n  - {shape: box, instances: {file: i.csv}}\n");
    try {
      load_scene(scene);
    } catch (const SceneError& e) {
      return e.messages.front();
    }
    return std::string("no error");
  };
  const std::string file = dir.file("i.csv");
  CHECK(first_error("x,y,z,w,x,y,z\n") == file +
                                              ":1:1: error: the header must be x,y,z,qw,qx,qy,qz "
                                              "or x,y,z,qw,qx,qy,qz,s, got \"x,y,z,w,x,y,z\"");
  CHECK(first_error("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n1,2,oops,1,0,0,0\n") ==
        file + ":3:5: error: \"z\" must be a finite number, got \"oops\"");
  CHECK(first_error("x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0\n") ==
        file + ":2:1: error: a row needs 7 values, this one has 6");
  CHECK(first_error("x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0\n") ==
        file + ":2:7: error: the quaternion (qw, qx, qy, qz) is zero");
  CHECK(first_error("x,y,z,qw,qx,qy,qz\n0,0,nan,1,0,0,0\n") ==
        file + ":2:5: error: \"z\" must be a finite number, got \"nan\"");
  CHECK(first_error("") ==
        file + ":1:1: error: the instances file is empty (it needs the header x,y,z,qw,qx,qy,qz)");
}

TEST_CASE("Bad scatter and instances keys are located errors", "[many][errors]") {
  const auto first = test::first_error;
  CHECK(first("camera: {}\nnodes:\n  - {name: a, scatter: {count: 3, within: [[0, 0, 0], [1, 1, "
              "1]]}}\n") ==
        "test.yaml:3:15: error: node \"a\" has scatter or instances but no shape to copy");
  CHECK(first("camera: {}\nnodes:\n  - {name: a, shape: box, scatter: {within: [[0, 0, 0], [1, 1, "
              "1]]}}\n") == "test.yaml:3:36: error: scatter in node \"a\" needs a \"count\"");
  CHECK(first("camera: {}\nnodes:\n  - {name: a, shape: box, scatter: {count: -1, within: [[0, 0, "
              "0], [1, 1, 1]]}}\n") ==
        "test.yaml:3:44: error: \"count\" in scatter in node \"a\" must be a whole number of 0 or "
        "more");
  CHECK(first("camera: {}\nnodes:\n  - {name: a, shape: box, scatter: {count: 1e12, within: [[0, "
              "0, 0], [1, 1, 1]]}}\n") ==
        "test.yaml:3:44: error: \"count\" in scatter in node \"a\" is 1e+12; the format allows "
        "at most 5e+07");
  // Within the format's bound but not this machine's memory (here made 1 GiB): refused
  // before a single instance is made, with what it would need.
  ::setenv("QUATRAY_MEMORY_BYTES", "1073741824", 1);
  const std::string big = first(
      "camera: {}\nnodes:\n  - {name: a, shape: box, scatter: {count: 10000000, within: [[0, "
      "0, 0], [1, 1, 1]]}}\n");
  ::unsetenv("QUATRAY_MEMORY_BYTES");
  CHECK(big ==
        "test.yaml:3:44: error: \"count\" in scatter in node \"a\" of 1e+07 needs about 4.5 GiB "
        "for its instances, more than this machine can spare (1.0 GiB)");
  CHECK(first("camera: {}\nnodes:\n  - {name: a, shape: box, instances: {file: nope.csv}}\n")
            .find("instances file \"nope.csv\"") != std::string::npos);
  CHECK(first("camera: {}\nnodes:\n  - {name: a, shape: box, scatter: {count: 1, within: [[0, 0, "
              "0], [1, 1, 1]]}, instances: {file: x.csv}}\n") ==
        "test.yaml:3:80: error: node \"a\" has both scatter and instances; give one");
}
