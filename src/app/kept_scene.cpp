#include "app/kept_scene.hpp"

#include "app/moment.hpp"

namespace quatray {

KeptScene::KeptScene(const Device& device, std::shared_ptr<const Scene> scene)
    : device_(device), scene_(std::move(scene)) {}

KeptScene::~KeptScene() = default;

std::vector<PosedNode> KeptScene::posed_at(double t, double fps) {
  const Scene& scene = *scene_;
  if (!instances_) {
    std::vector<PosedNode> posed = pose(scene, t);
    instances_ = std::make_unique<InstancedScene>(device_, scene, posed, t);
    ++builds_;
    if (!(scene.camera.shutter > 0)) {
      posed_at_ = t;
      return posed;
    }
  }
  // Instances that do not move need nothing, nor instances already at t (serve's quick
  // pass and its full one share a t; so do a notebook's renders at several sizes).
  if (instances_->moving_count() == 0 || posed_at_ == t) return pose(scene, t);
  posed_at_.reset();
  try {
    std::vector<PosedNode> posed = pose_instances(*instances_, scene, t, fps);
    posed_at_ = t;
    return posed;
  } catch (...) {
    // A pose that failed half-way (a transform out of range, a stop) leaves some
    // instances moved and others not.
    instances_.reset();
    throw;
  }
}

}  // namespace quatray
