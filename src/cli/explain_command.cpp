// quatray explain: every node's rotation, locally and in the world, in the three
// forms a lecturer checks on a slide. The layout is fixed so scripts can read it.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/render_setup.hpp"
#include "load/loader.hpp"
#include "scene/diagnostics.hpp"
#include "scene/pose.hpp"

namespace quatray {

namespace {

std::string number(double x) {
  if (std::abs(x) < 5e-7) x = 0.0;  // never print -0.000000
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  return buf;
}

template <typename... T>
std::string list(T... values) {
  std::string out = "[";
  bool first = true;
  for (double v : {static_cast<double>(values)...}) {
    out += (first ? "" : ", ") + number(v);
    first = false;
  }
  return out + "]";
}

void print_rotation(const char* frame, const Quat& q, const Mat3& m) {
  const AxisAngle aa = axis_angle(q);
  std::printf("  %s q = %s\n", frame, list(q.w, q.x, q.y, q.z).c_str());
  std::printf("  %s axis = %s angle = %s\n", frame, list(aa.axis.x, aa.axis.y, aa.axis.z).c_str(),
              number(degrees_from_radians(aa.radians)).c_str());
  std::printf("  %s matrix = [%s, %s, %s]\n", frame, list(m[0][0], m[1][0], m[2][0]).c_str(),
              list(m[0][1], m[1][1], m[2][1]).c_str(), list(m[0][2], m[1][2], m[2][2]).c_str());
}

void print_entry(const std::string& name, const Quat& local, const Mat3& parent_from_local_rotation,
                 const Quat& world, const Mat4& world_from_local) {
  std::printf("%s\n", name.c_str());
  print_rotation("local", local, parent_from_local_rotation);
  print_rotation("world", world, rotation_matrix(world));
  const glm::dvec4 origin = world_from_local[3];
  std::printf("  world position = %s\n", list(origin.x, origin.y, origin.z).c_str());
}

/// Copy k of a scatter or instances node is "<node name>[k]"; its local rotation is
/// its own, in the node's frame.
void print_copies(const Scene& scene, const Node& node, const PosedNode& p, double t) {
  const InstanceSet& set = scene.instance_sets[node.instance_set];
  for (std::size_t k = 0; k < set.size(); ++k) {
    const Quat local = copy_rotation(set, k, t);
    print_entry(node.name + "[" + std::to_string(k) + "]", local, rotation_matrix(local),
                p.world_rotation * local, p.world_from_local * node_from_copy(set, k, t));
  }
}

int explain(const Options& o) {
  const Scene scene = load_scene_or_model(o.scene, o);
  const double t = time_for(scene, o);
  const std::vector<PosedNode> posed = pose(scene, t);
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const PosedNode& p = posed[i];
    print_entry(scene.nodes[i].name, p.local_rotation, p.parent_from_local_rotation, p.world_rotation,
                p.world_from_local);
    if (scene.nodes[i].instance_set >= 0) print_copies(scene, scene.nodes[i], p, t);
  }
  return kExitOk;
}

}  // namespace

int run_explain(const Options& o) {
  return exit_status_of([&] { return explain(o); });
}

}  // namespace quatray
