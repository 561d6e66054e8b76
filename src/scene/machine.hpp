#pragma once
// What this machine has, for the checks that refuse work that could not fit.

#include <cstddef>

namespace quatray {

/// Bytes of physical memory; the environment variable QUATRAY_MEMORY_BYTES, when set
/// to a positive whole number, stands in for it (to test the limits, or to keep
/// quatray within a share of a machine).
std::size_t physical_memory();

/// What one scene's geometry may take: three quarters of physical_memory(), the budget
/// the loader holds scatters and tessellations to.
inline double spare_memory() {
  return 0.75 * static_cast<double>(physical_memory());
}

}  // namespace quatray
