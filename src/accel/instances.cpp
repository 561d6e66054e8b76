#include "accel/instances.hpp"

#include <chrono>

#include "scene/diagnostics.hpp"

namespace quatray {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Prototype build_prototype(const Device& device, const Scene& scene, int shape_index) {
  const ShapeDesc& shape = scene.shapes[shape_index];
  try {
    return Prototype(device, build_shape(shape));
  } catch (const GeometryError& e) {
    const SourceLoc at = shape.file_loc.line ? shape.file_loc : shape.loc;
    throw SceneError{{scene.source_path + ":" + std::to_string(at.line) + ":" +
                      std::to_string(at.column) + ": error: " + e.what() + " (shape \"" +
                      shape.name + "\")"}};
  }
}

}  // namespace

InstancedScene::InstancedScene(const Device& device, const Scene& scene,
                               const std::vector<PosedNode>& posed, bool sequence)
    : device_(device) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> prototype_of_shape(scene.shapes.size(), -1);
  for (const Node& node : scene.nodes) {
    if (node.shape < 0 || prototype_of_shape[node.shape] >= 0) continue;
    prototype_of_shape[node.shape] = static_cast<int>(prototypes_.size());
    prototypes_.push_back(build_prototype(device, scene, node.shape));
  }
  prototype_seconds_ = seconds_since(start);

  const auto top_start = std::chrono::steady_clock::now();
  top_ = rtcNewScene(device.handle());
  rtcSetSceneBuildQuality(top_, sequence ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM);
  if (sequence) rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC);
  std::vector<bool> moves(scene.nodes.size(), false);
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    node_parents_.push_back(node.parent);
    moves[i] = node.motion >= 0 || (node.parent >= 0 && moves[node.parent]);
    if (node.shape < 0) continue;
    if (moves[i]) moving_.push_back(static_cast<unsigned>(instances_.size()));
    InstanceInfo info;
    info.node = static_cast<int>(i);
    info.prototype = prototype_of_shape[node.shape];
    info.material = node.material;
    const unsigned id = static_cast<unsigned>(instances_.size());
    instances_.push_back(info);
    RTCGeometry g = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, prototypes_[info.prototype].scene());
    rtcSetGeometryTimeStepCount(g, 1);
    rtcAttachGeometryByID(top_, g, id);  // instID in hits is then our index
    rtcReleaseGeometry(g);
  }
  for (unsigned id = 0; id < instances_.size(); ++id)
    set_transform(id, posed[instances_[id].node].world_from_local);
  commit_top_level();
  top_level_seconds_ = seconds_since(top_start);
}

InstancedScene::~InstancedScene() {
  if (top_) rtcReleaseScene(top_);
}

InstanceFrame frame_of(const Mat4& world_from_local) {
  return {glm::mat4(world_from_local), glm::mat4(glm::inverse(world_from_local)),
          glm::mat3(glm::transpose(glm::inverse(Mat3(world_from_local))))};
}

void InstancedScene::set_transform(unsigned id, const Mat4& world_from_local) {
  InstanceInfo& info = instances_[id];
  info.frame = frame_of(world_from_local);
  RTCGeometry g = rtcGetGeometry(top_, id);
  if (info.stepped) {
    rtcSetGeometryTimeStepCount(g, 1);
    info.stepped = false;
  }
  // Embree reads a 3x4 column-major affine matrix, i.e. glm's first three rows per column.
  float xfm[12];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) xfm[3 * c + r] = info.frame.world_from_local[c][r];
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  // A changed instance must be committed again, or Embree keeps the old transform.
  rtcCommitGeometry(g);
}

void InstancedScene::update(const std::vector<PosedNode>& posed) {
  for (unsigned id : moving_) set_transform(id, posed[instances_[id].node].world_from_local);
  time_steps_ = 1;
  commit_top_level();
}

void InstancedScene::commit_top_level() {
  const auto start = std::chrono::steady_clock::now();
  rtcCommitScene(top_);
  device_.check("build the top-level scene");
  top_level_seconds_ = seconds_since(start);
}

}  // namespace quatray
