#pragma once
// Fuzz inputs that loaders read from files: written to a file of this process's own
// in /dev/shm (memory, so runs stay fast), with the extension the loader dispatches on.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace quatray::fuzz {

inline std::string write_input(const uint8_t* data, std::size_t size, const std::string& ext) {
  const std::string path = "/dev/shm/quatray-fuzz-" + std::to_string(::getpid()) + ext;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace quatray::fuzz
