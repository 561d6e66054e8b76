#include "app/kept_scene.hpp"

#include "scene/moment.hpp"

namespace quatray {

KeptScene::KeptScene(const Device& device, std::shared_ptr<const Scene> scene,
                     PrototypeCache* cache)
    : device_(device), scene_(std::move(scene)), cache_(cache) {}

KeptScene::~KeptScene() = default;

const std::vector<PosedNode>& KeptScene::posed_at(double t, double fps) {
  if (!instances_) {
    instances_ = std::make_unique<InstancedScene>(device_, *scene_, t, false, cache_);
    ++builds_;
  }
  try {
    // Nothing is done for a moment the instances are posed at already (serve's quick
    // pass and its full one share a t; so do a notebook's renders at several sizes).
    return instances_->pose_at(t, shutter_seconds(*scene_, fps));
  } catch (...) {
    // A pose that failed half-way (a transform out of range, a stop) leaves some
    // instances moved and others not.
    instances_.reset();
    throw;
  }
}

}  // namespace quatray
