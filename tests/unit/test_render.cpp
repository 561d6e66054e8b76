// Renders whose content follows from the scene by reasoning: directions, patterns,
// normals under scale, shadows, reflection, alpha, and determinism.
#include <cstring>
#include <random>

#include "render/sampler.hpp"
#include "render_support.hpp"

using namespace quatray;
using test::covered;
using test::render_scene;

namespace {
/// An orthographic view down −Z showing [−2, 2]² on a 64x64 image, alpha on.
std::string ortho_scene(const std::string& nodes, const std::string& extra = "") {
  return "output: {width: 64, height: 64, samples: 1, alpha: true}\n"
         "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n" +
         extra + "nodes:\n" + nodes;
}
int px(double world_x) {
  return static_cast<int>((world_x + 2) / 4 * 64);
}
int py(double world_y) {
  return static_cast<int>((2 - world_y) / 4 * 64);
}
}  // namespace

TEST_CASE("An arrow along +Y turned −90° about Z points to the image's right", "[render]") {
  const Image up = render_scene(ortho_scene("  - {shape: arrow, scale: 1.5}\n"));
  CHECK(covered(up, px(0), py(1.2)));
  CHECK_FALSE(covered(up, px(1.2), py(0)));
  const Image turned = render_scene(
      ortho_scene("  - {shape: arrow, scale: 1.5, rotate: {axis: [0, 0, 1], angle: -90}}\n"));
  CHECK(covered(turned, px(1.2), py(0)));  // tip region, right of centre
  CHECK(covered(turned, px(0.3), py(0)));  // shaft
  CHECK_FALSE(covered(turned, px(-0.5), py(0)));
  CHECK_FALSE(covered(turned, px(0), py(1.2)));
  CHECK_FALSE(covered(turned, px(0), py(-1.2)));
}

TEST_CASE("A parent rotating by A with a child rotating by B equals one node turned B then A",
          "[render][hierarchy]") {
  const std::string a = "{axis: [1, 1, 0], angle: 50}", b = "{axis: [0, 0, 1], angle: 70}";
  const std::string extra =
      "materials: {c: {pattern: checker, scale: 2, color2: [0.1, 0.2, 0.9]}}\n";
  const Image nested = render_scene(
      ortho_scene("  - {rotate: " + a + ", children: [{shape: box, material: c, rotate: " + b +
                      ", scale: 2}]}\n",
                  extra));
  const Image single = render_scene(ortho_scene(
      "  - {shape: box, material: c, rotate: [" + b + ", " + a + "], scale: 2}\n", extra));
  int differing = 0;
  for (std::size_t i = 0; i < nested.pixels.size(); ++i)
    if (glm::length(nested.pixels[i] - single.pixels[i]) > 1e-4f) ++differing;
  CHECK(differing == 0);
  // and the other order is a different picture
  const Image swapped = render_scene(ortho_scene(
      "  - {shape: box, material: c, rotate: [" + a + ", " + b + "], scale: 2}\n", extra));
  int changed = 0;
  for (std::size_t i = 0; i < nested.pixels.size(); ++i)
    if (glm::length(nested.pixels[i] - swapped.pixels[i]) > 1e-2f) ++changed;
  CHECK(changed > 100);
}

TEST_CASE("Patterns live in object space and turn with the object", "[render][pattern]") {
  // Stripes along x on a plane facing the camera: columns alternate, rows do not.
  const std::string extra =
      "ambient: 1\nlights: []\nmaterials: {s: {pattern: stripes, scale: 1, color: [1, 1, 1], "
      "color2: [0, 0, 0], diffuse: 0}}\n";
  const Image flat = render_scene(ortho_scene(
      "  - {shape: plane, material: s, rotate: {axis: [1, 0, 0], angle: 90}}\n", extra));
  CHECK(flat.at(px(0.5), py(0.5)).r > 0.9f);   // floor(0.5) = 0: colour
  CHECK(flat.at(px(-0.5), py(0.5)).r < 0.1f);  // floor(-0.5) = −1: colour2
  CHECK(flat.at(px(0.5), py(-0.5)).r > 0.9f);
  // Turned 90° about the view axis, the stripes run across instead.
  const Image turned =
      render_scene(ortho_scene("  - {shape: plane, material: s, rotate: [{axis: [1, 0, 0], angle: "
                               "90}, {axis: [0, 0, 1], angle: 90}]}\n",
                               extra));
  // Object x now runs along world y: rows alternate, columns do not.
  CHECK(turned.at(px(0.5), py(0.5)).r > 0.9f);
  CHECK(turned.at(px(-0.5), py(0.5)).r > 0.9f);
  CHECK(turned.at(px(0.5), py(-0.5)).r < 0.1f);
}

TEST_CASE("Shading normals stay right under non-uniform scale", "[render][normals]") {
  // Ellipsoid x²/4 + y² + z² = 1 seen along −Z, lit along −Z: brightness is n_z,
  // with n ∝ (x/4, y, z). At x = 1, y = 0: n_z = 0.866 / |(0.25, 0, 0.866)| = 0.961.
  const std::string extra =
      "ambient: 0\nlights: [{type: directional, direction: [0, 0, -1], shadows: false}]\n"
      "materials: {w: {color: [1, 1, 1], diffuse: 1}}\n";
  const Image image = render_scene(
      "output: {width: 65, height: 65, samples: 1}\n"
      "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n" +
      extra + "nodes: [{shape: sphere, material: w, scale: [2, 1, 1]}]\n");
  // Pixel 48's centre is at x = (48.5 / 65) · 4 − 2 = 0.985.
  const double x = 48.5 / 65 * 4 - 2, z = std::sqrt(1 - x * x / 4);
  const double nz = z / std::sqrt(x * x / 16 + z * z);
  CHECK(image.at(48, 32).r == Approx(nz).margin(2e-3));
}

TEST_CASE("Hard shadows: a sphere shades the plane below it", "[render][shadow]") {
  const std::string scene =
      "output: {width: 64, height: 64, samples: 1}\n"
      "camera: {position: [0, 10, 0], look_at: [0, 0, 0], up: [0, 0, -1], projection: "
      "orthographic, height: 8}\n"
      "ambient: 0.1\nlights: [{type: directional, direction: [0, -1, 0]}]\n"
      "nodes:\n  - {shape: plane}\n  - {shape: sphere, translate: [2, 2, 0], scale: 0.5}\n";
  const Image image = render_scene(scene);
  // World (x, z) → pixel: x right, z down (up is −Z).
  auto at = [&](double x, double z) {
    return image.at(static_cast<int>((x + 4) / 8 * 64), static_cast<int>((z + 4) / 8 * 64));
  };
  CHECK(at(-2, -2).r == Approx(0.8 * (0.1 + 0.9)).margin(1e-3));  // lit: albedo (ambient + diffuse)
  // Light from +x+y: the sphere's shadow falls around the origin, off the sphere's own image.
  const std::string off_axis =
      "output: {width: 64, height: 64, samples: 1}\n"
      "camera: {position: [0, 10, 0], look_at: [0, 0, 0], up: [0, 0, -1], projection: "
      "orthographic, height: 8}\n"
      "ambient: 0.1\nlights: [{type: directional, direction: [-1, -1, 0]}]\n"
      "nodes:\n  - {shape: plane}\n  - {shape: sphere, translate: [2, 2, 0], scale: 0.5}\n";
  const Image slanted = render_scene(off_axis);
  auto at2 = [&](double x, double z) {
    return slanted.at(static_cast<int>((x + 4) / 8 * 64), static_cast<int>((z + 4) / 8 * 64));
  };
  CHECK(at2(0.05, 0).r == Approx(0.8 * 0.1).margin(1e-3));  // in the shadow: ambient only
  CHECK(at2(-2, 0).r > 0.4f);
}

TEST_CASE("Mirror reflection and the background gradient", "[render][reflect]") {
  const Image image = render_scene(
      "output: {width: 32, height: 32, samples: 1, max_depth: 2}\n"
      "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n"
      "background: {top: [0, 1, 0], bottom: [0, 0, 1]}\nlights: []\nambient: 0\n"
      "materials: {mirror: {reflect: 1, diffuse: 0}}\n"
      "nodes: [{shape: plane, material: mirror, scale: 0.2, rotate: {axis: [1, 0, 0], angle: "
      "90}}]\n");
  // The mirror faces the camera and sends rays back along +Z, level with the horizon.
  const glm::vec4 mirror = image.at(16, 16);
  CHECK(mirror.g == Approx(0.5).margin(1e-5));
  CHECK(mirror.b == Approx(0.5).margin(1e-5));
  // Camera rays that miss take the gradient by image row: top row ≈ top colour.
  CHECK(image.at(0, 0).g == Approx(1 - 0.5 / 32).margin(1e-5));
  CHECK(image.at(0, 31).b == Approx(1 - 0.5 / 32).margin(1e-5));
}

TEST_CASE("Alpha: background pixels get alpha 0, covered pixels 1, edges between",
          "[render][alpha]") {
  const Image image = render_scene(
      "output: {width: 32, height: 32, samples: 16, alpha: true}\n"
      "camera: {position: [0, 0, 10], projection: orthographic, height: 4}\n"
      "nodes: [{shape: sphere}]\n");
  CHECK(image.at(0, 0).a == 0.0f);
  CHECK(image.at(0, 0).r == 0.0f);
  CHECK(image.at(16, 16).a == 1.0f);
  int partial = 0;
  for (const auto& p : image.pixels) partial += p.a > 0 && p.a < 1;
  CHECK(partial > 20);  // antialiased rim
}

TEST_CASE("The same scene gives identical pixels on 1 and 2 threads", "[render][determinism]") {
  const std::string scene = R"(
output: {width: 96, height: 64, samples: 4, max_depth: 3}
camera: {position: [3, 4, 8], look_at: [0, 0.5, 0]}
lights: [{type: directional, direction: [-1, -2, -1]}, {type: point, position: [2, 4, 3], intensity: 10}]
materials:
  floor: {pattern: checker, reflect: 0.3}
  shiny: {color: [0.9, 0.3, 0.2], specular: 0.5, reflect: 0.2}
nodes:
  - {shape: plane, material: floor}
  - {shape: torus, material: shiny, translate: [0, 1, 0], rotate: {axis: [1, 0.3, 0], angle: 60}}
  - {shape: sphere, material: floor, translate: [-1.5, 0.5, 1], scale: 0.5}
)";
  const Image one = render_scene(scene, 1);
  const Image two = render_scene(scene, 2);
  REQUIRE(one.pixels.size() == two.pixels.size());
  CHECK(std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(glm::vec4)) ==
        0);
}

TEST_CASE("Camera packets fill their 16 lanes with whole blocks of pixels and samples",
          "[render][packets]") {
  CHECK(packet_shape(4).width == 2);
  CHECK(packet_shape(4).height == 2);
  CHECK(packet_shape(4).samples == 4);
  CHECK(packet_shape(1).samples == 1);
  for (int count = 1; count <= 64; ++count) {
    const PacketShape shape = packet_shape(count);
    CHECK(shape.width * shape.height * shape.samples == 16);
    CHECK(4 % shape.width == 0);  // blocks of a 4x4 pixel block
    CHECK(4 % shape.height == 0);
    CHECK(count % shape.samples == 0);
  }
}

TEST_CASE("A pixel is the mean of its samples in order, whatever pixels share its packets",
          "[render][packets]") {
  // Odd sizes leave partial blocks at the right and bottom; the sample counts give
  // packets of 2x2 pixels x 4 samples, 4x2 x 2 and 4x4 x 1.
  for (int count : {1, 2, 3, 4, 6, 8}) {
    const std::string yaml = "output: {width: 23, height: 14, samples: " + std::to_string(count) +
                             ", max_depth: 1}\n" + R"(
camera: {position: [2, 3, 6], look_at: [0, 0.5, 0]}
background: {top: [0.2, 0.3, 0.6], bottom: [0.9, 0.9, 0.8]}
lights: [{type: directional, direction: [-1, -2, -1]}, {type: point, position: [2, 4, 3], intensity: 10}]
materials:
  floor: {pattern: checker, reflect: 0.3}
  shiny: {color: [0.9, 0.3, 0.2], specular: 0.5}
nodes:
  - {shape: plane, material: floor}
  - {shape: torus, material: shiny, translate: [0, 1, 0], rotate: {axis: [1, 0.3, 0], angle: 60}}
)";
    const Image image = render_scene(yaml);
    const Scene scene = test::load(yaml);
    Device device;
    InstancedScene instances(device, scene);
    const CameraModel camera(scene.camera, 23, 14);
    const Tracer tracer(scene, instances, glm::normalize(scene.camera.up), 1, scene.lights);
    const SamplePattern pattern(count);
    int differing = 0;
    for (int y = 0; y < 14; ++y)
      for (int x = 0; x < 23; ++x) {
        glm::vec3 sum(0.0f);
        RayCounts counts;
        for (int i = 0; i < count; ++i) {
          const glm::dvec2 o = pattern.offset(x, y, i);
          sum += tracer.trace_camera(camera.ray(x + o.x, y + o.y), (y + o.y) / 14, counts).color;
        }
        differing += glm::vec3(image.at(x, y)) != sum * (1.0f / static_cast<float>(count));
      }
    INFO(count << " samples a pixel");
    CHECK(differing == 0);
  }
}

TEST_CASE("Samples: one at the pixel centre, else stratified in 2D and in each axis",
          "[render][sampler]") {
  CHECK(SamplePattern(1).offset(3, 7, 0) == glm::dvec2(0.5, 0.5));
  for (int count : {4, 5, 16, 17}) {
    const SamplePattern pattern(count);
    const int m = static_cast<int>(std::sqrt(count)), n = (count + m - 1) / m;
    std::vector<int> column(m), row(count);
    for (int i = 0; i < count; ++i) {
      const glm::dvec2 o = pattern.offset(10, 20, i);
      REQUIRE(o.x >= 0);
      REQUIRE(o.x < 1);
      REQUIRE(o.y >= 0);
      REQUIRE(o.y < 1);
      ++column[static_cast<int>(o.x * m)];
      ++row[static_cast<int>(o.y * count)];
    }
    for (int c : row) CHECK(c == 1);  // one sample in each of `count` horizontal strata
    for (int c : column) CHECK(c <= n);
    CHECK(pattern.offset(10, 20, 1) == SamplePattern(count).offset(10, 20, 1));
    CHECK(pattern.offset(10, 20, 1) != pattern.offset(11, 20, 1));
  }
}

namespace {

// Kensler's listings as first written here, with plain division: the reference the
// precomputed SamplePattern must equal bit for bit.
uint32_t reference_permute(uint32_t i, uint32_t l, uint32_t p) {
  uint32_t w = l - 1;
  w |= w >> 1, w |= w >> 2, w |= w >> 4, w |= w >> 8, w |= w >> 16;
  do {
    i ^= p, i *= 0xe170893du, i ^= p >> 16, i ^= (i & w) >> 4, i ^= p >> 8;
    i *= 0x0929eb3fu, i ^= p >> 23, i ^= (i & w) >> 1, i *= 1u | p >> 27;
    i *= 0x6935fa69u, i ^= (i & w) >> 11, i *= 0x74dcb303u, i ^= (i & w) >> 2;
    i *= 0x9e501cc3u, i ^= (i & w) >> 2, i *= 0xc860a3dfu, i &= w, i ^= i >> 5;
  } while (i >= l);
  return (i + p) % l;
}
double reference_hash(uint32_t i, uint32_t p) {
  i ^= p, i ^= i >> 17, i ^= i >> 10, i *= 0xb36534e5u, i ^= i >> 12, i ^= i >> 21;
  i *= 0x93fc4795u, i ^= 0xdf6e307fu, i ^= i >> 17, i *= 1u | p >> 18;
  return i * (1.0 / 4294967296.0);
}
uint32_t reference_pixel(int x, int y, uint32_t frame) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               frame * 0xcb1ab31fu;
  h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15;
  return h;
}
glm::dvec2 reference_offset(int x, int y, int index, int count) {
  if (count <= 1) return {0.5, 0.5};
  const uint32_t p = reference_pixel(x, y, 0), total = static_cast<uint32_t>(count);
  const uint32_t m = static_cast<uint32_t>(std::sqrt(static_cast<double>(count)));
  const uint32_t n = (total + m - 1) / m;
  const uint32_t s = reference_permute(static_cast<uint32_t>(index), total, p * 0x51633e2du);
  const uint32_t sx = reference_permute(s % m, m, p * 0x68bc21ebu);
  const uint32_t sy = reference_permute(s / m, n, p * 0x02e5be93u);
  const double jx = reference_hash(s, p * 0x967a889bu), jy = reference_hash(s, p * 0x368cc8b7u);
  return {(sx + (sy + jx) / n) / m, (s + jy) / total};
}
double reference_time(int x, int y, int index, int count, uint32_t frame) {
  if (count <= 1) return 0.5;
  const uint32_t p = reference_pixel(x, y, frame + 0x9e3779b9u), n = static_cast<uint32_t>(count);
  const uint32_t stratum = reference_permute(static_cast<uint32_t>(index), n, p * 0x2e5be93u);
  return (stratum + reference_hash(static_cast<uint32_t>(index), p * 0x68bc21ebu)) / n;
}

}  // namespace

TEST_CASE("Division by a fixed divisor is exact for every dividend", "[render][sampler]") {
  std::mt19937 random(7);
  std::vector<uint32_t> divisors = {1,     2,           3,           4,           5,          7,
                                    9,     16,          17,          100,         641,        65535,
                                    65536, 0x7fffffffu, 0x80000000u, 0xfffffffeu, 0xffffffffu};
  for (int k = 0; k < 200; ++k)
    divisors.push_back(random() | 1u), divisors.push_back(random() % 5000 + 1);
  std::vector<uint32_t> dividends = {0,           1,           2,           3,
                                     0x7fffffffu, 0x80000000u, 0xfffffffeu, 0xffffffffu};
  for (int k = 0; k < 2000; ++k) dividends.push_back(random());
  int wrong = 0;
  for (uint32_t d : divisors) {
    const FixedDivisor fixed(d);
    for (uint32_t a : dividends) wrong += fixed.quotient(a) != a / d || fixed.remainder(a) != a % d;
    for (uint32_t a = 0; a < 3 * d && a < 100000; ++a)
      wrong += fixed.quotient(a) != a / d || fixed.remainder(a) != a % d;
  }
  CHECK(wrong == 0);
}

TEST_CASE("Precomputed sample patterns equal Kensler's formulas with plain division",
          "[render][sampler]") {
  int wrong = 0, compared = 0;
  for (int count = 1; count <= 100; ++count) {
    const SamplePattern pattern(count);
    for (int y : {0, 1, 7, 719, 4095, 32767})
      for (int x : {0, 3, 1279, 32767})
        for (int i = 0; i < count; ++i, ++compared) {
          wrong += pattern.offset(x, y, i) != reference_offset(x, y, i, count);
          wrong += pattern.time(x, y, i, 12) != reference_time(x, y, i, count, 12);
        }
  }
  CHECK(compared == 24 * 5050);  // every sample of every count
  CHECK(wrong == 0);
}

TEST_CASE("A matrix-interpolated pose that collapses flat renders as nothing, not a crash",
          "[render][matrix]") {
  const Scene scene = test::load(
      "camera: {position: [0, 0, 6]}\n"
      "nodes:\n  - shape: box\n    animate:\n      interpolation: matrix\n      keys:\n"
      "        - {time: 0, rotate: {axis: [0, 1, 0], angle: 0}}\n"
      "        - {time: 2, rotate: {axis: [0, 1, 0], angle: 180}}\n");
  Device device;
  for (double t : {0.9, 1.0}) {
    InstancedScene instances(device, scene, t);
    RenderSettings s{32, 32, 4, 2, true, 0};
    RenderStats stats;
    const Image image = render(scene, instances, s, stats);
    int covered = 0;
    for (const auto& p : image.pixels) {
      REQUIRE(std::isfinite(p.r));
      covered += p.a > 0;
    }
    if (t == 1.0) CHECK(covered == 0);  // x and z collapse: a line seen end-on is nothing
    if (t == 0.9) CHECK(covered > 0);   // thin, but there
  }
}

TEST_CASE("Image sizes that would exhaust memory are refused before allocating",
          "[render][limits]") {
  const std::size_t gib = std::size_t(1) << 30;
  CHECK(image_bytes(1920, 1080) == 1920u * 1080u * 20u);
  CHECK(image_memory_problem(1920, 1080, 24 * gib).empty());
  const std::string problem = image_memory_problem(32768, 32768, 24 * gib);
  CHECK(problem ==
        "a 32768x32768 image needs 20.0 GiB, more than this machine can spare (24.0 GiB)");
  CHECK_FALSE(image_memory_problem(16384, 16384, 4 * gib).empty());
}
