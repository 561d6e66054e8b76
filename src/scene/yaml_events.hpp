#pragma once
// A pull stream over libyaml's event parser: the loader builds the scene straight
// from these events, without a document tree, so memory stays flat for large scenes.
// Anchors and aliases are supported by recording an anchored value's events and
// replaying them where an alias names it.
//
// libyaml is most of a large scene's loading time, so for a large text it runs on a
// thread of its own, a few thousand events ahead of the loader (a pipeline of two
// stages), and the text's longest block sequence is parsed in chunks on further
// threads. The loader sees exactly what a single-threaded parse would give it: the
// same events, and each parse error reported when the loader reaches the event that
// follows it.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scene/diagnostics.hpp"

namespace quatray {

enum class YamlEventKind { MappingStart, MappingEnd, SequenceStart, SequenceEnd, Scalar, End };

struct YamlEvent {
  YamlEventKind kind = YamlEventKind::End;
  std::string value;    ///< scalars only
  bool quoted = false;  ///< a quoted scalar is always a string, never a number
  SourceLoc loc;        ///< 1-based
};

/// Events parsed in one go, with the errors met on the way.
struct YamlBatch {
  struct Error {
    std::size_t before;  ///< reported when the reader reaches events[before]
    SourceLoc loc;
    std::string message;
    bool stops;  ///< the parser read no further (failed() from then on)
  };
  std::vector<YamlEvent> events;  ///< the last batch ends with End
  std::vector<Error> errors;
  bool last = false;
};

/// Which texts are parsed on several threads, and how.
struct YamlThreads {
  /// Texts of this many bytes or more are parsed on a second thread, and their longest
  /// block sequence in chunks of this many items on further threads (yaml_chunks.hpp).
  static constexpr std::size_t kFromBytes = 1 << 20;
  static constexpr std::size_t kItemsPerChunk = 256;

  std::size_t from_bytes = kFromBytes;
  std::size_t items_per_chunk = kItemsPerChunk;  ///< 0: never in chunks
  unsigned count = 0;  ///< at most; 0: TBB's limit (quatray --threads), 1: none
};

class YamlEvents {
 public:
  /// Reads YAML (or JSON) text; syntax errors go to diag, after which only End follows.
  YamlEvents(std::string text, Diagnostics& diag, YamlThreads threads = {});
  ~YamlEvents();
  YamlEvents(const YamlEvents&) = delete;
  YamlEvents& operator=(const YamlEvents&) = delete;

  const YamlEvent& peek();
  YamlEvent next();
  /// True once a syntax error was reported (the rest of the file was not read).
  bool failed() const { return failed_; }
  /// How the text is parsed (for tests): its longest sequence in chunks, and whether a
  /// chunk that did not parse on its own sent the rest to one parse of the whole text.
  bool chunked() const;
  bool chunks_fell_back() const;

 private:
  class Parser;

  const YamlEvent& front();
  void fill();
  void produce_ahead();
  YamlBatch take_queued();

  std::string text_;
  Diagnostics& diag_;
  std::unique_ptr<Parser> parser_;
  bool failed_ = false;
  YamlBatch batch_;
  std::size_t cursor_ = 0;
  std::size_t next_error_ = 0;
  const YamlEvent end_{};

  // The second thread's queue of parsed batches (empty when parsing in this thread).
  std::thread ahead_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<YamlBatch> queued_;
  std::exception_ptr ahead_failure_;
  bool stop_ = false;
};

}  // namespace quatray
