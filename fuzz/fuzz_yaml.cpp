// libFuzzer target, differential: the YAML event stream of a text parsed as a whole
// and with its longest block sequence cut into chunks parsed on worker threads
// (src/scene/yaml_chunks.hpp) must be the same, errors and their moments included.
// The first byte picks the chunk size (1 to 4 items), the rest is the text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scene/yaml_events.hpp"

namespace {

std::vector<std::string> observed(const std::string& text, quatray::YamlThreads threads) {
  quatray::Diagnostics diag("fuzz.yaml");
  quatray::YamlEvents events(text, diag, threads);
  std::vector<std::string> seen;
  for (;;) {
    const std::size_t errors = diag.size();
    const quatray::YamlEvent e = events.next();
    seen.push_back(std::to_string(static_cast<int>(e.kind)) + " " + e.value + " " +
                   (e.quoted ? "q " : "p ") + std::to_string(e.loc.line) + ":" +
                   std::to_string(e.loc.column) + " " + std::to_string(errors) +
                   (events.failed() ? " failed" : ""));
    if (e.kind == quatray::YamlEventKind::End) break;
  }
  for (const std::string& message : diag.formatted()) seen.push_back(message);
  return seen;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::size_t per_chunk = 1 + data[0] % 4;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto whole = observed(text, {SIZE_MAX, 0, 1});
  const auto cut = observed(text, {0, per_chunk, 2});
  if (whole != cut) {
    std::size_t i = 0;
    while (i < whole.size() && i < cut.size() && whole[i] == cut[i]) ++i;
    std::fprintf(stderr, "chunks of %zu differ at event %zu: %s | %s\n", per_chunk, i,
                 i < whole.size() ? whole[i].c_str() : "(none)",
                 i < cut.size() ? cut[i].c_str() : "(none)");
    std::abort();
  }
  return 0;
}
