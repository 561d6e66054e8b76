#pragma once
// Stopping long builds. Tessellating a fine shape or building a large BVH can take a
// minute; a stop request (SIGINT or SIGTERM: the command line raises the flag) must be
// answered within a second, so those loops poll the flag and throw Interrupted, which
// the command line reports like a render stopped between tiles.

#include <atomic>
#include <stdexcept>

namespace quatray {

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

/// The flag long work polls; the command line sets it once. Null (the default): never.
void set_stop_flag(const std::atomic<bool>* flag);
bool stop_requested();

inline void throw_if_stopped() {
  if (stop_requested()) throw Interrupted();
}

}  // namespace quatray
