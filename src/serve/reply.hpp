#pragma once
// An HTTP answer as `serve`'s handlers make it, before cpp-httplib sends it.

#include <functional>
#include <string>

namespace quatray::serve {

struct Reply {
  int status = 200;
  std::string content_type;
  std::string body;
  /// The Server-Timing header's entries ("scene;dur=1.2, render;dur=40"), milliseconds:
  /// what the latency benchmark reads in the browser; empty: none.
  std::string timing;
  /// When set, the body instead: called once the status is sent, it hands the answer to
  /// `out` piece by piece, each sent as it comes (chunked), so that no answer is whole in
  /// memory: a million scattered copies are a gigabyte of /explain.json.
  std::function<void(const std::function<void(const std::string&)>& out)> stream;
};

/// A plain-text answer: the message and a newline.
inline Reply text_reply(int status, const std::string& message) {
  return {status, "text/plain; charset=utf-8", message + "\n", {}, {}};
}

/// Thrown by a render handler whose cancel flag was raised: a newer render took its place.
struct Superseded {};

}  // namespace quatray::serve
