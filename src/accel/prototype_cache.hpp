#pragma once
// Prototypes kept between InstancedScenes built from successive loads of one scene (what
// `serve` does as a parameter slider is dragged): a shape whose geometry came out the same,
// vertex for vertex, reuses the BVH already built instead of building it again. Building
// BVHs is most of what a reload costs; a parameter seldom changes a shape.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "accel/prototypes.hpp"

namespace quatray {

class PrototypeCache {
 public:
  /// The prototype of `geometry` (not deformable): one kept whose geometry is equal in
  /// every byte, else one built now and kept. Safe to call from several threads.
  std::shared_ptr<Prototype> get(const Device& device, const ShapeGeometry& geometry);
  /// Forgets every prototype no InstancedScene holds any more, so that what is kept is
  /// bounded by the scenes alive.
  void drop_unused();
  std::size_t size();
  /// Prototypes reused rather than built, since the cache was made.
  std::size_t reused();

 private:
  std::mutex mutex_;
  /// Keyed by the geometry's bytes: equal keys are equal geometry, no hash to trust.
  std::unordered_map<std::string, std::shared_ptr<Prototype>> kept_;
  std::size_t reused_ = 0;
};

}  // namespace quatray
