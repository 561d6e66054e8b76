#pragma once
// A two-joint glTF bar you can work out by hand, bent 90° at its elbow by the file's
// animation (options for every accessor type and for bad data), and its vertices
// posed by hand: shared by the skinning tests in-process and through the binary.
#include <cmath>
#include <iomanip>

#include "geometry/world_mesh.hpp"
#include "gltf_support.hpp"
#include "loader_support.hpp"

namespace quatray::test {

inline constexpr int kFloat = 5126, kUbyte = 5121, kUshort = 5123;

/// Rows of the bar: y = 0, 0.5, 1, 1.5, 2, two vertices each (x = ∓0.1); joint 1's
/// weight per row. The elbow (joint 1) is at y = 1.
inline const std::vector<float> kJoint1Weight = {0, 0.25f, 0.5f, 1, 1};

struct Bar {
  int weight_type = kFloat;
  int joint_type = kUbyte;
  int sets = 1;              ///< 2: joint 1's weight in WEIGHTS_1
  float weight_scale = 1;    ///< not 1: unnormalised float weights
  bool inverse_bind = true;  ///< false: no inverseBindMatrices (identity)
  int matrices = 2;          ///< inverse bind matrices written
  std::string joints = "[0, 1]";
  int bad_joint_vertex = -1;  ///< this vertex names joint 2
  int weights_written = 10;   ///< WEIGHTS_0 elements written
  float poison = 0;           ///< added to vertex 2's first weight
  bool morph = false;
  bool drop_weights_1 = false;
  bool flex = false;  ///< a second animation, "Flex": the elbow to −90° in 2 s
};

/// A weight as stored in `type` (normalized integers: rounded) and read back.
inline double stored(double w, int type) {
  const double max = type == kUbyte ? 255 : type == kUshort ? 65535 : 0;
  return max ? std::round(w * max) / max : w;
}

inline std::string write_bar(const TempDir& dir, const std::string& name, const Bar& o) {
  GltfBuilder b;
  std::vector<float> positions;
  std::vector<uint16_t> triangles;
  for (int r = 0; r < 5; ++r)
    positions.insert(positions.end(), {-0.1f, 0.5f * r, 0, 0.1f, 0.5f * r, 0});
  for (uint16_t r = 0; r < 4; ++r) {
    const uint16_t a = uint16_t(2 * r);
    triangles.insert(triangles.end(),
                     {a, uint16_t(a + 1), uint16_t(a + 3), a, uint16_t(a + 3), uint16_t(a + 2)});
  }
  const int position = b.floats(positions, "VEC3"), index = b.indices(triangles);
  // Set 0 holds joint 0 (and, with one set, joint 1); set 1 holds joint 1.
  std::vector<std::vector<int>> joints(o.sets);
  std::vector<std::vector<float>> weights(o.sets);
  for (int v = 0; v < 10; ++v) {
    const double w1 = stored(kJoint1Weight[v / 2], o.weight_type);
    const double w0 = 1 - w1;
    joints[0].insert(joints[0].end(), {0, o.sets == 1 ? 1 : 0, 0, v == o.bad_joint_vertex ? 2 : 0});
    weights[0].insert(weights[0].end(), {float(w0), o.sets == 1 ? float(w1) : 0.0f, 0, 0});
    if (o.sets == 2) {
      joints[1].insert(joints[1].end(), {1, 0, 0, 0});
      weights[1].insert(weights[1].end(), {float(w1), 0, 0, 0});
    }
  }
  weights[0][8] += o.poison;
  std::string attributes = "\"POSITION\": " + std::to_string(position);
  for (int s = 0; s < o.sets; ++s) {
    std::vector<float> w = weights[s];
    if (s == 0) w.resize(4 * std::size_t(o.weights_written));
    for (float& x : w) x *= o.weight_scale;
    int weight_accessor;
    if (o.weight_type == kFloat) {
      weight_accessor = b.floats(w, "VEC4");
    } else {
      const double max = o.weight_type == kUbyte ? 255 : 65535;
      std::vector<int> q;
      for (float x : w) q.push_back(int(std::lround(x * max)));
      weight_accessor = b.integers(q, o.weight_type, "VEC4", true);
    }
    const int joint_accessor = b.integers(joints[s], o.joint_type, "VEC4", false);
    attributes += ", \"JOINTS_" + std::to_string(s) + "\": " + std::to_string(joint_accessor);
    if (!(s == 1 && o.drop_weights_1))
      attributes += ", \"WEIGHTS_" + std::to_string(s) + "\": " + std::to_string(weight_accessor);
  }
  std::vector<float> matrices;
  for (int m = 0; m < o.matrices; ++m)
    matrices.insert(matrices.end(),
                    {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, m == 1 ? -1.0f : 0, 0, 1});
  const int ibm = b.floats(matrices, "MAT4");
  const float s45 = float(std::sin(M_PI / 4)), c45 = float(std::cos(M_PI / 4));
  const int times = b.floats({0, 1}, "SCALAR");
  const int turns = b.floats({0, 0, 0, 1, 0, 0, s45, c45}, "VEC4");
  const int flex_times = b.floats({0, 2}, "SCALAR");
  const int flex_turns = b.floats({0, 0, 0, 1, 0, 0, -s45, c45}, "VEC4");
  const std::string flex =
      ", {\"name\": \"Flex\", \"samplers\": [{\"input\": " + std::to_string(flex_times) +
      ", \"output\": " + std::to_string(flex_turns) +
      "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}}]}";
  const std::string morph =
      o.morph
          ? ", \"targets\": [{\"POSITION\": " + std::to_string(b.floats(positions, "VEC3")) + "}]"
          : "";
  const std::string body =
      "\"scene\": 0, \"scenes\": [{\"nodes\": [0, 2]}], \"nodes\": ["
      "{\"name\": \"root\", \"children\": [1]}, {\"name\": \"elbow\", \"translation\": [0, 1, 0]},"
      // glTF ignores a skinned mesh node's own transform: this one must not show.
      "{\"name\": \"bar\", \"mesh\": 0, \"skin\": 0, \"translation\": [3, 0, 0]},"
      "{\"name\": \"stray\"}],"
      "\"meshes\": [{\"name\": \"bar\", \"primitives\": [{\"attributes\": {" +
      attributes + "}, \"indices\": " + std::to_string(index) + morph +
      "}]}],"
      "\"skins\": [{\"joints\": " +
      o.joints +
      (o.inverse_bind ? ", \"inverseBindMatrices\": " + std::to_string(ibm) : std::string()) +
      "}], \"animations\": [{\"samplers\": [{\"input\": " + std::to_string(times) +
      ", \"output\": " + std::to_string(turns) +
      "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}}]}" +
      (o.flex ? flex : std::string()) + "]";
  return b.write(dir.file(""), name, body);
}

inline std::string scene_importing(const TempDir& dir, const std::string& file,
                                   const std::string& method) {
  return dir.write("scene.yaml",
                   "camera: {}\nnodes:\n  - {name: model, import: " + file +
                       ", translate: [5, 0, 0], rotate: {axis: [1, 0, 0], angle: 90}" +
                       (method.empty() ? "" : ", skin_method: " + method) + "}\n");
}

inline Vec3 rotated_z(const Vec3& v, double angle) {
  return {std::cos(angle) * v.x - std::sin(angle) * v.y,
          std::sin(angle) * v.x + std::cos(angle) * v.y, v.z};
}

/// Vertex v of the bar posed at elbow angle θ, worked out by hand: the elbow joint is
/// J₁ = T(c) R(θ) with c = (0, 1, 0), its inverse bind matrix T(−c) (or identity), and
/// joint 0 is the identity. Then, in the importing node's frame (T(5, 0, 0) R_x(90°)):
inline Vec3 by_hand(const Vec3& v, double w1, double theta, bool dual_quaternion,
                    bool inverse_bind) {
  const Vec3 c(0, 1, 0);
  Vec3 p;
  if (!dual_quaternion) {  // glTF's formula: Σ wᵢ Jᵢ IBMᵢ v
    p = (1 - w1) * v + w1 * (c + rotated_z(inverse_bind ? v - c : v, theta));
  } else {
    // Both joints turn about the same line through c (joint 0 by 0): their blended unit
    // dual quaternion turns about it too, by φ with tan(φ/2) = w₁ sin(θ/2) / (w₀ + w₁ cos(θ/2)).
    const double phi =
        2 * std::atan2(w1 * std::sin(theta / 2), (1 - w1) + w1 * std::cos(theta / 2));
    p = c + rotated_z(v - c, phi);
  }
  return {p.x + 5, -p.z, p.y};
}

/// The bar's world vertices as quatray poses them (the export's WorldMesh).
inline std::vector<Vec3> posed_bar(const Scene& scene, double time) {
  const WorldMesh mesh(scene, time);
  std::vector<Vec3> out;
  mesh.for_each_instance([&](const WorldInstance& instance) {
    if (instance.name != "model/bar") return;
    for (std::size_t v = 0; v < instance.mesh->positions.size(); ++v)
      out.emplace_back(instance.position(v));
  });
  return out;
}

inline void check_bar(const Scene& scene, const Bar& o, bool dual_quaternion) {
  for (const double time : {0.0, 0.5, 1.0}) {
    const std::vector<Vec3> posed = posed_bar(scene, time);
    REQUIRE(posed.size() == 10);
    const double theta = radians_from_degrees(90 * time);
    for (int v = 0; v < 10; ++v) {
      const Vec3 rest(v % 2 ? 0.1 : -0.1, 0.5 * (v / 2), 0);
      const Vec3 expected = by_hand(rest, stored(kJoint1Weight[v / 2], o.weight_type), theta,
                                    dual_quaternion, o.inverse_bind);
      INFO(std::setprecision(9) << "t = " << time << ", vertex " << v << ": " << posed[v].x << ", "
                                << posed[v].y << ", " << posed[v].z << " against " << expected.x
                                << ", " << expected.y << ", " << expected.z);
      CHECK(glm::distance(posed[v], expected) < 2e-6);
    }
  }
}

}  // namespace quatray::test
