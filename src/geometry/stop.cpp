#include "geometry/stop.hpp"

namespace quatray {

namespace {
std::atomic<const std::atomic<bool>*> flag{nullptr};
}

void set_stop_flag(const std::atomic<bool>* f) {
  flag.store(f);
}

bool stop_requested() {
  const std::atomic<bool>* f = flag.load(std::memory_order_relaxed);
  return f && f->load(std::memory_order_relaxed);
}

}  // namespace quatray
