#include "load/includes.hpp"

#include <algorithm>
#include <filesystem>

namespace quatray::loading {

namespace {

// Bounds on the work a scene can ask for: includes nest at most this deep, and a
// scene reads at most this many included files (one file included twice counts twice).
constexpr std::size_t kMaxIncludeDepth = 16;
constexpr std::size_t kMaxIncludedFiles = 256;

std::string chain_text(const std::vector<std::string>& chain, std::size_t from,
                       const std::string& again) {
  std::string text;
  for (std::size_t i = from; i < chain.size(); ++i)
    text += std::filesystem::path(chain[i]).filename().string() + " -> ";
  return text + std::filesystem::path(again).filename().string();
}

}  // namespace

void read_included_files(const std::string& including, const std::vector<IncludeRef>& refs,
                         const ReadAccess& access, Diagnostics& including_diag,
                         std::vector<std::string>& chain, std::vector<IncludedFile>& out) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(including).parent_path();
  for (const IncludeRef& ref : refs) {
    const Phrase what = "the included file " + in_quotes(ref.path);
    fs::path path(ref.path);
    if (path.is_relative()) path = folder / path;
    const std::string resolved = path.lexically_normal().string();
    if (const std::string refusal = access.refusal(resolved); !refusal.empty()) {
      including_diag.error(ref.loc, what + " may not be read: " + refusal);
      continue;
    }
    std::error_code ec;
    const std::string canonical = fs::weakly_canonical(resolved, ec).string();
    const auto seen = std::find(chain.begin(), chain.end(), canonical);
    if (seen != chain.end()) {
      including_diag.error(ref.loc, "including " + in_quotes(ref.path) + " closes a cycle: " +
                                        chain_text(chain, seen - chain.begin(), canonical));
      continue;
    }
    if (chain.size() >= kMaxIncludeDepth || out.size() >= kMaxIncludedFiles) {
      including_diag.error(ref.loc, what + " is one too many: includes nest at most " +
                                        std::to_string(kMaxIncludeDepth) + " deep and a scene " +
                                        "reads at most " + std::to_string(kMaxIncludedFiles));
      continue;
    }
    IncludedFile file{resolved, {}, {}, Diagnostics(resolved)};
    try {
      file.text = read_input_file(resolved);
    } catch (const InputFileError& e) {
      including_diag.error(ref.loc, what + " cannot be read: " + e.what());
      continue;
    }
    file.preamble = read_preamble(file.text, file.diag);
    chain.push_back(canonical);
    read_included_files(resolved, file.preamble.includes, access, file.diag, chain, out);
    chain.pop_back();
    out.push_back(std::move(file));
  }
}

}  // namespace quatray::loading
