// libFuzzer target, differential: the YAML event stream of a text parsed as a whole
// and with its longest block sequence cut into chunks parsed on worker threads
// (src/scene/yaml_chunks.hpp) must be the same, errors and their moments included.
// The first byte picks the chunk size (1 to 4 items), the rest is the text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "yaml_trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::size_t per_chunk = 1 + data[0] % 4;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto whole = quatray::test::yaml_trace(text, {SIZE_MAX, 0, 1});
  const auto cut = quatray::test::yaml_trace(text, {0, per_chunk, 2});
  const std::string difference = quatray::test::first_difference(whole, cut);
  if (!difference.empty() || whole.faults || cut.faults) {
    std::fprintf(stderr, "chunks of %zu: %s; faults %d / %d\n", per_chunk, difference.c_str(),
                 whole.faults, cut.faults);
    std::abort();
  }
  return 0;
}
