#pragma once
// The explorer page's files (src/serve/ui/), compiled into the program by
// cmake/embed_files.cmake: `serve` reads no file to answer GET / or /ui/NAME.

#include <string_view>

namespace quatray::serve {

struct UiFile {
  std::string_view name;  ///< e.g. "index.html", "explorer.js"
  std::string_view type;  ///< the media type it is served as
  std::string_view body;
};

/// The file called `name` under src/serve/ui/, or null.
const UiFile* find_ui_file(std::string_view name);

}  // namespace quatray::serve
