#include "scene/machine.hpp"

#include <unistd.h>

#include <cstdlib>

namespace quatray {

std::size_t physical_memory() {
  if (const char* forced = std::getenv("QUATRAY_MEMORY_BYTES")) {
    char* end = nullptr;
    const unsigned long long bytes = std::strtoull(forced, &end, 10);
    if (end && *end == '\0' && bytes > 0) return static_cast<std::size_t>(bytes);
  }
  return static_cast<std::size_t>(::sysconf(_SC_PHYS_PAGES)) *
         static_cast<std::size_t>(::sysconf(_SC_PAGE_SIZE));
}

}  // namespace quatray
