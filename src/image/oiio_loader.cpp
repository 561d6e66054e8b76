// Finding and loading libquatray_oiio.so (see oiio_module.hpp).
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "image/oiio_module.hpp"

namespace quatray::oiio {

#ifdef QUATRAY_OIIO_LINKED
const Api& api() {
  return *quatray_oiio_api();
}  // the sanitizer builds (src/CMakeLists.txt)

std::string module_path() {
  return "";  // linked in
}
#else
namespace {

constexpr const char* kModuleName = "libquatray_oiio.so";

std::filesystem::path program_folder() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return {};
  path[n] = '\0';
  return std::filesystem::path(path).parent_path();
}

std::vector<std::string> candidates() {
  std::vector<std::string> places;
  if (const char* chosen = std::getenv("QUATRAY_OIIO_MODULE"); chosen && *chosen)
    places.push_back(chosen);
  const std::filesystem::path folder = program_folder();
  if (!folder.empty()) {
    places.push_back((folder / kModuleName).string());
    places.push_back((folder / ".." / "lib" / "quatray" / kModuleName).string());
  }
#ifdef QUATRAY_OIIO_MODULE_PATH
  places.push_back(QUATRAY_OIIO_MODULE_PATH);  // the build tree, for tests and tools
#endif
  return places;
}

std::string loaded_from;  // the module's path, once loaded

const Api* load(std::string* problem) {
  for (const std::string& place : candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(place, ec)) continue;
    void* module = ::dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      *problem = ::dlerror();
      return nullptr;
    }
    using Entry = const Api* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(module, "quatray_oiio_api"));
    const Api* api = entry ? entry() : nullptr;
    if (!api || api->abi_version != kAbiVersion) {
      *problem = place + " is not this quatray's OpenImageIO module";
      return nullptr;
    }
    loaded_from = std::filesystem::weakly_canonical(place, ec).string();
    return api;  // kept loaded for the life of the process
  }
  *problem = std::string(kModuleName) + " was not found beside the program";
  return nullptr;
}

}  // namespace

const Api& api() {
  static std::once_flag once;
  static const Api* loaded = nullptr;
  static std::string problem;
  std::call_once(once, [] { loaded = load(&problem); });
  if (!loaded)
    throw ImageWriteError("this needs OpenImageIO, which quatray loads from " +
                          std::string(kModuleName) + ": " + problem +
                          " (or set QUATRAY_OIIO_MODULE to its path)");
  return *loaded;
}

std::string module_path() {
  api();
  return loaded_from;
}
#endif

}  // namespace quatray::oiio
