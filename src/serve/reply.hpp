#pragma once
// An HTTP answer as `serve`'s handlers make it, before cpp-httplib sends it.

#include <string>

namespace quatray::serve {

struct Reply {
  int status = 200;
  std::string content_type;
  std::string body;
  /// The Server-Timing header's entries ("scene;dur=1.2, render;dur=40"), milliseconds:
  /// what the latency benchmark reads in the browser; empty: none.
  std::string timing;
};

/// A plain-text answer: the message and a newline.
inline Reply text_reply(int status, const std::string& message) {
  return {status, "text/plain; charset=utf-8", message + "\n", {}};
}

/// Thrown by a render handler whose cancel flag was raised: a newer render took its place.
struct Superseded {};

}  // namespace quatray::serve
