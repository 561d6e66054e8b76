#include "accel/instances.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace quatray {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

InstancedScene::InstancedScene(const Device& device, const Scene& scene, double time, bool sequence,
                               PrototypeCache* cache)
    : device_(device), scene_(scene), time_(time) {
  auto start = std::chrono::steady_clock::now();
  posed_ = pose(scene, time);
  times_.pose = seconds_since(start);
  start = std::chrono::steady_clock::now();
  std::vector<int> prototype_of_shape(scene.shapes.size(), -1);
  std::vector<int> prototype_of_node(scene.nodes.size(), -1);
  std::vector<PosedNode> bind;  // the scene at t = 0, where skins get their weights
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    if (node.shape < 0) continue;
    if (node.skin >= 0) {
      if (bind.empty()) bind = time == 0 ? posed_ : pose(scene, 0.0);
      prototype_of_node[i] = add_skinned_prototype(static_cast<int>(i), bind);
      continue;
    }
    if (prototype_of_shape[node.shape] < 0) {
      prototype_of_shape[node.shape] = static_cast<int>(prototypes_.size());
      const ShapeGeometry geometry = build_scene_shape(scene, node.shape);
      prototypes_.push_back(cache ? cache->get(device, geometry)
                                  : std::make_shared<Prototype>(device, geometry));
    }
    prototype_of_node[i] = prototype_of_shape[node.shape];
  }
  deform_skins({posed_});
  times_.prototypes = seconds_since(start);

  top_ = rtcNewScene(device.handle());
  try {
    build_top_level(time, sequence, prototype_of_node);
  } catch (...) {
    // A transform out of range or a stop request: the destructor will not run, and the
    // top-level scene holds references to every prototype's.
    rtcReleaseScene(top_);
    top_ = nullptr;
    throw;
  }
  shutter_ = 0.0;
}

void InstancedScene::build_top_level(double time, bool sequence,
                                     const std::vector<int>& prototype_of_node) {
  const auto start = std::chrono::steady_clock::now();
  rtcSetSceneBuildQuality(top_, sequence ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
  if (sequence) rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC);
  // Reserved: at a million copies, growing the vector by doubling cost 7 % of making
  // the instances (perf, bench --stages).
  std::size_t count = 0;
  for (const Node& node : scene_.nodes)
    if (node.shape >= 0)
      count += node.instance_set < 0 ? 1 : scene_.instance_sets[node.instance_set].size();
  instances_.reserve(count);
  std::vector<bool> moves(scene_.nodes.size(), false);
  for (std::size_t i = 0; i < scene_.nodes.size(); ++i) {
    const Node& node = scene_.nodes[i];
    moves[i] = node.motion >= 0 || (node.parent >= 0 && moves[node.parent]);
    if (node.shape < 0) continue;
    const int prototype = prototype_of_node[i];
    if (node.instance_set < 0) {
      // A skinned node's instance is committed with its deformed prototype each frame.
      add_instance(static_cast<int>(i), -1, prototype, node.material, moves[i] || node.skin >= 0);
      continue;
    }
    const InstanceSet& set = scene_.instance_sets[node.instance_set];
    const bool copies_move = moves[i] || !set.spin_axes.empty();
    for (std::size_t k = 0; k < set.size(); ++k)
      add_instance(static_cast<int>(i), static_cast<int>(k), prototype, node.material, copies_move);
  }
  times_.create = seconds_since(start);
  const auto posing_start = std::chrono::steady_clock::now();
  for (unsigned id = 0; id < instances_.size(); ++id)
    set_transform(id, world_from_local(instances_[id], posed_, time), time);
  times_.transforms = seconds_since(posing_start);
  commit_top_level();
}

const std::vector<PosedNode>& InstancedScene::pose_at(double time, double shutter) {
  // Without anything moving a shutter changes nothing: the instances stay as built.
  if (moving_.empty()) shutter = 0;
  if (shutter_ && time_ == time && *shutter_ == shutter) return posed_;
  shutter_.reset();  // until the instances are all posed
  const auto start = std::chrono::steady_clock::now();
  posed_ = pose(scene_, time);
  time_ = time;
  times_.pose = seconds_since(start);
  if (shutter > 0)
    update_shutter(time, time + shutter);
  else if (!moving_.empty())
    update(time);
  shutter_ = shutter;
  return posed_;
}

InstancedScene::~InstancedScene() {
  if (top_) rtcReleaseScene(top_);
}

void InstancedScene::add_instance(int node, int copy, int prototype, int material, bool moves) {
  const unsigned id = static_cast<unsigned>(instances_.size());
  if (moves) moving_.push_back(id);
  InstanceInfo info;
  info.node = node;
  info.copy = copy;
  info.prototype = prototype;
  info.material = material;
  instances_.push_back(info);
  RTCGeometry g = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(g, prototypes_[prototype]->scene());  // one time step, as made
  rtcAttachGeometryByID(top_, g, id);  // instID in hits is then our index
  rtcReleaseGeometry(g);
}

Mat4 InstancedScene::world_from_local(const InstanceInfo& info, const std::vector<PosedNode>& posed,
                                      double time) const {
  const Mat4& node = posed[info.node].world_from_local;
  if (info.copy < 0) return node;
  return node * node_from_copy(scene_.instance_sets[scene_.nodes[info.node].instance_set],
                               info.copy, time);
}

Quat InstancedScene::world_rotation(const InstanceInfo& info, const std::vector<PosedNode>& posed,
                                    double time) const {
  const Quat& node = posed[info.node].world_rotation;
  if (info.copy < 0) return node;
  return node *
         copy_rotation(scene_.instance_sets[scene_.nodes[info.node].instance_set], info.copy, time);
}

bool InstancedScene::traceable(const InstanceInfo& info, const Mat4& m, double time) const {
  const Mat3 linear(m);
  const Vec3 t(m[3]);
  double frobenius2 = 0;
  for (int c = 0; c < 3; ++c) frobenius2 += glm::dot(linear[c], linear[c]);
  const double reach = std::max(std::sqrt(frobenius2), glm::length(t));
  if (!std::isfinite(reach) || reach > kMaxTraceCoordinate) {
    const Node& node = scene_.nodes[info.node];
    char text[96];
    std::snprintf(text, sizeof text,
                  " at t = %g s reaches %g, beyond the %g single precision can trace", time, reach,
                  kMaxTraceCoordinate);
    throw scene_error_at(scene_, node.loc,
                         "node \"" + node.name + "\"" +
                             (info.copy < 0 ? "" : " (copy " + std::to_string(info.copy) + ")") +
                             (std::isfinite(reach) ? text : " has a transform that is not finite"));
  }
  // |det| / |L|² is at most the smallest singular value: a lower bound on the scale.
  // A zero scale makes both sides 0 (as does one whose determinant underflows), so the
  // determinant must be positive too.
  const double det = std::abs(glm::determinant(linear));
  return det > 0 && det >= kMinTraceScale * frobenius2;
}

void InstancedScene::set_hidden(unsigned id, bool hidden) {
  InstanceInfo& info = instances_[id];
  if (info.hidden == hidden) return;
  info.hidden = hidden;
  RTCGeometry g = rtcGetGeometry(top_, id);
  if (hidden)
    rtcDisableGeometry(g);
  else
    rtcEnableGeometry(g);
}

void InstancedScene::set_transform(unsigned id, const Mat4& world_from_local, double time) {
  InstanceInfo& info = instances_[id];
  RTCGeometry g = rtcGetGeometry(top_, id);
  if (info.stepped) {
    rtcSetGeometryTimeStepCount(g, 1);
    info.stepped = false;
  }
  // A zero-size instance is not drawn at this moment; its old transform stays.
  const bool drawn = traceable(info, world_from_local, time);
  set_hidden(id, !drawn);
  if (!drawn) {
    rtcCommitGeometry(g);  // the time step count may have changed
    return;
  }
  info.world_from_local = glm::mat4x3(glm::mat4(world_from_local));
  // Embree reads a 3x4 column-major affine matrix: glm::mat4x3's layout exactly.
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, &info.world_from_local[0][0]);
  // A changed instance must be committed again, or Embree keeps the old transform.
  rtcCommitGeometry(g);
}

int InstancedScene::add_skinned_prototype(int node, const std::vector<PosedNode>& bind) {
  // Embree's analytic sphere has no vertices to move: a skinned sphere is a mesh, as
  // the export writes it.
  const ShapeGeometry geometry =
      build_scene_shape(scene_, scene_.nodes[node].shape, SphereAs::Mesh);
  skins_.emplace_back(scene_, node, geometry, bind);
  skin_prototypes_.push_back(static_cast<int>(prototypes_.size()));
  prototypes_.push_back(std::make_shared<Prototype>(device_, geometry, true));
  return skin_prototypes_.back();
}

void InstancedScene::deform_skins(const std::vector<std::vector<PosedNode>>& poses) {
  for (std::size_t s = 0; s < skins_.size(); ++s) {
    SkinnedShape& skin = skins_[s];
    Prototype& prototype = *prototypes_[skin_prototypes_[s]];
    prototype.set_time_steps(static_cast<unsigned>(poses.size()));
    for (unsigned step = 0; step < poses.size(); ++step) {
      skin.set_pose(poses[step]);
      prototype.deform(step, [&](unsigned part, glm::vec3* positions, glm::vec3* normals) {
        skin.deform(part, positions, normals);
      });
    }
    prototype.recommit();
  }
  device_.check("deform a skinned mesh");
}

void InstancedScene::update(double time) {
  const auto start = std::chrono::steady_clock::now();
  deform_skins({posed_});
  for (unsigned id : moving_)
    set_transform(id, world_from_local(instances_[id], posed_, time), time);
  times_.transforms = seconds_since(start);
  time_steps_ = 1;
  commit_top_level();
}

void InstancedScene::commit_top_level() {
  const auto start = std::chrono::steady_clock::now();
  commit_or_stop(top_);
  device_.check("build the top-level scene");
  times_.commit = seconds_since(start);
}

}  // namespace quatray
