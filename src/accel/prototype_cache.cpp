#include "accel/prototype_cache.hpp"

namespace quatray {

namespace {

template <typename T>
void append_bytes(std::string& key, const std::vector<T>& items) {
  const std::size_t count = items.size();
  key.append(reinterpret_cast<const char*>(&count), sizeof count);
  key.append(reinterpret_cast<const char*>(items.data()), count * sizeof(T));
}

/// Everything a Prototype is made from, as bytes (the count before each array keeps the
/// parts apart). Skin influences are not in it: a deformable prototype is never shared.
std::string key_of(const ShapeGeometry& geometry) {
  std::string key;
  for (const ShapePart& part : geometry.parts) {
    const double color[4] = {
        part.fixed_color ? 1.0 : 0.0, part.fixed_color ? part.fixed_color->r : 0.0,
        part.fixed_color ? part.fixed_color->g : 0.0, part.fixed_color ? part.fixed_color->b : 0.0};
    const float radius = part.sphere_radius;
    key += part.kind == ShapePart::Kind::Sphere ? 'S' : 'T';
    key.append(reinterpret_cast<const char*>(&radius), sizeof radius);
    key.append(reinterpret_cast<const char*>(color), sizeof color);
    append_bytes(key, part.mesh.positions);
    append_bytes(key, part.mesh.normals);
    append_bytes(key, part.mesh.triangles);
  }
  return key;
}

}  // namespace

std::shared_ptr<Prototype> PrototypeCache::get(const Device& device,
                                               const ShapeGeometry& geometry) {
  std::string key = key_of(geometry);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = kept_.find(key);
    if (found != kept_.end()) {
      ++reused_;
      return found->second;
    }
  }
  // Built outside the lock: another thread's load need not wait for this BVH. Two threads
  // building the same geometry at once each get a correct prototype; one of them is kept.
  auto built = std::make_shared<Prototype>(device, geometry);
  std::lock_guard<std::mutex> lock(mutex_);
  return kept_.emplace(std::move(key), built).first->second;
}

void PrototypeCache::drop_unused() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = kept_.begin(); it != kept_.end();)
    it = it->second.use_count() == 1 ? kept_.erase(it) : std::next(it);
}

std::size_t PrototypeCache::size() {
  std::lock_guard<std::mutex> lock(mutex_);
  return kept_.size();
}

std::size_t PrototypeCache::reused() {
  std::lock_guard<std::mutex> lock(mutex_);
  return reused_;
}

}  // namespace quatray
