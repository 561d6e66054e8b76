// explain reports every copy of `scatter` and `instances` in full double, as the
// format defines it, though rendering keeps the copies in single precision: each copy's
// numbers are held against a computation written here from the format's text (its own
// SplitMix64, Shoemake's formula, the Hamilton product), to about 1e-15.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <regex>

#include "cli_support.hpp"

using quatray::test::quatray_cli;
using quatray::test::Run;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Q {
  double w, x, y, z;
};

Q product(const Q& a, const Q& b) {  // Hamilton
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// What one node line of explain --json holds, in its order: local q, axis, angle,
/// matrix (rows), the same for world, then the position.
std::vector<double> expected_numbers(const Q& local, const Q& world, const double position[3]) {
  std::vector<double> out;
  for (const Q& q : {local, world}) {
    out.insert(out.end(), {q.w, q.x, q.y, q.z});
    const double v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    out.insert(out.end(), {q.x / v, q.y / v, q.z / v, 2 * std::atan2(v, q.w) * 180 / kPi});
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    out.insert(out.end(), {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                           2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                           2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
  }
  out.insert(out.end(), position, position + 3);
  return out;
}

/// The numbers on the line of explain --json that names `name`.
std::vector<double> json_line_numbers(const std::string& json, const std::string& name) {
  const std::size_t at = json.find("{\"name\": \"" + name + "\"");
  REQUIRE(at != std::string::npos);
  std::string line = json.substr(at, json.find('\n', at) - at);
  line = line.substr(line.find(',') + 1);  // past the name
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
  std::vector<double> numbers;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), number);
       it != std::sregex_iterator(); ++it)
    numbers.push_back(std::strtod(it->str().c_str(), nullptr));
  return numbers;
}

void check_close(const std::vector<double>& got, const std::vector<double>& expected) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("number " << i << ": " << got[i] << " against " << expected[i]);
    CHECK(std::abs(got[i] - expected[i]) <= 1e-15 * std::max(1.0, std::abs(expected[i])));
  }
}

std::string six_decimals(const double v[3]) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.6f, %.6f, %.6f]", v[0], v[1], v[2]);
  return text;
}

/// Both scenes' node: translated, and turned 120° about (1, 1, 1), which maps x to y,
/// y to z and z to x exactly, so that the expected world position needs no rounding.
const std::string kNode = "translate: [1, 2, 3], rotate: {quaternion: [0.5, 0.5, 0.5, 0.5]}";
const Q kNodeQ{0.5, 0.5, 0.5, 0.5};
void node_world_position(const double p[3], double out[3]) {
  out[0] = 1 + p[2], out[1] = 2 + p[0], out[2] = 3 + p[1];
}

}  // namespace

TEST_CASE("explain reports CSV copies as the numbers parsed, in full", "[explain][many]") {
  quatray::test::TempDir dir;
  const double p[3] = {123456.789, -0.1, 98765.4321};
  const double raw[4] = {0.123456789012345678, 0.9876543210987654, -0.3333333333333333,
                         0.7071067811865476};
  dir.write("rows.csv",
            "x,y,z,qw,qx,qy,qz,s\n0,0,0,1,0,0,0,1\n"
            "123456.789,-0.1,98765.4321,0.123456789012345678,0.9876543210987654,"
            "-0.3333333333333333,0.7071067811865476,1.1\n");
  const std::string scene =
      dir.write("s.yaml", "camera: {}\nnodes:\n  - {name: rows, shape: box, " + kNode +
                              ", instances: {file: rows.csv}}\n");
  const Run json = quatray_cli("explain " + scene + " --json", dir);
  REQUIRE(json.status == 0);
  const double n = std::sqrt(raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2] + raw[3] * raw[3]);
  const Q local{raw[0] / n, raw[1] / n, raw[2] / n, raw[3] / n};
  double world_p[3];
  node_world_position(p, world_p);
  check_close(json_line_numbers(json.out, "rows[1]"),
              expected_numbers(local, product(kNodeQ, local), world_p));

  // Six decimals of the double: single precision would print 123458.789062.
  const Run text = quatray_cli("explain " + scene, dir);
  REQUIRE(text.status == 0);
  CHECK(six_decimals(world_p) == "[98766.432100, 123458.789000, 2.900000]");
  CHECK(text.out.find("rows[1]\n") != std::string::npos);
  CHECK(text.out.find("  world position = " + six_decimals(world_p) + "\n") != std::string::npos);
}

TEST_CASE("explain reports scattered copies as drawn from the seed, in full", "[explain][many]") {
  quatray::test::TempDir dir;
  const std::string scene = dir.write(
      "s.yaml", "camera: {}\nnodes:\n  - {name: cloud, shape: box, " + kNode +
                    ", scatter: {count: 4, seed: 1234567, within: [[100000, -5, 0], [200000, 5, "
                    "1]], scale: [0.5, 2], spin: 33}}\n");
  const double t = 1.5;
  const Run json = quatray_cli("explain " + scene + " --json --time 1.5", dir);
  const Run text = quatray_cli("explain " + scene + " --time 1.5", dir);
  REQUIRE(json.status == 0);
  REQUIRE(text.status == 0);

  // The format's SplitMix64 and draws, copy after copy.
  uint64_t state = 1234567;
  auto uniform = [&state] {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const double low[3] = {100000, -5, 0}, high[3] = {200000, 5, 1};
  for (int k = 0; k < 4; ++k) {
    double p[3];
    for (int c = 0; c < 3; ++c) p[c] = low[c] + uniform() * (high[c] - low[c]);
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const Q own{std::sqrt(1 - u1) * std::sin(2 * kPi * u2),
                std::sqrt(1 - u1) * std::cos(2 * kPi * u2), std::sqrt(u1) * std::sin(2 * kPi * u3),
                std::sqrt(u1) * std::cos(2 * kPi * u3)};
    uniform();  // the scale: not in explain's numbers
    const double z = 2 * uniform() - 1, phi = 2 * kPi * uniform();
    const double r = std::sqrt(1 - z * z), half = 33 * t * kPi / 180 / 2;
    const Q spin{std::cos(half), r * std::cos(phi) * std::sin(half),
                 r * std::sin(phi) * std::sin(half), z * std::sin(half)};
    const Q local = product(spin, own);
    double world_p[3];
    node_world_position(p, world_p);
    const std::string name = "cloud[" + std::to_string(k) + "]";
    INFO(name);
    check_close(json_line_numbers(json.out, name),
                expected_numbers(local, product(kNodeQ, local), world_p));
    CHECK(text.out.find(name + "\n") != std::string::npos);
    CHECK(text.out.find("  world position = " + six_decimals(world_p) + "\n") != std::string::npos);
  }
}
