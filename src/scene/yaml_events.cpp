#include "scene/yaml_events.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <system_error>

#include <tbb/global_control.h>

#include "scene/yaml_chunks.hpp"

namespace quatray {

namespace {
bool is_container_start(YamlEventKind k) {
  return k == YamlEventKind::MappingStart || k == YamlEventKind::SequenceStart;
}
bool is_container_end(YamlEventKind k) {
  return k == YamlEventKind::MappingEnd || k == YamlEventKind::SequenceEnd;
}

constexpr std::size_t kBatchEvents = 2048;
constexpr std::size_t kBatchesAhead = 4;  // bounds the memory the second thread may fill

unsigned threads_allowed(unsigned asked) {
  if (asked > 0) return asked;
  return static_cast<unsigned>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}
}  // namespace

// libyaml's events turned into ours, with aliases replayed. It never touches the
// diagnostics, so that it can run on another thread: errors travel in the batch.
// The events come from one parse of the whole text, or (yaml_chunks.hpp) from a parse
// of the text around its longest block sequence with that sequence's items spliced in
// from chunks parsed on other threads.
class YamlEvents::Parser {
 public:
  /// workers: threads for chunks (0: one parse of the whole text).
  Parser(const std::string& text, std::size_t items_per_chunk, unsigned workers)
      : text_(text), libyaml_(std::make_unique<LibyamlParser>(text.data(), text.size())) {
    if (items_per_chunk > 0 && workers > 0) split(items_per_chunk, workers);
  }

  // region_ is set before any thread starts and never changed after.
  bool in_chunks() const { return region_.has_value(); }
  bool fell_back() const { return fell_back_; }

  YamlBatch next_batch() {
    YamlBatch batch;
    batch.events.reserve(kBatchEvents);
    batch_ = &batch;
    while (batch.events.size() < kBatchEvents) {
      if (finished_) {
        // Located where the text stopped, for "..., got the end of the file".
        batch.events.push_back({YamlEventKind::End, {}, false, end_loc_});
        batch.last = true;
        break;
      }
      RawEvent raw;
      if (next_raw(raw)) accept(raw);
    }
    batch_ = nullptr;
    return batch;
  }

 private:
  struct Recording {
    std::string anchor;
    std::vector<YamlEvent> events;
    int depth = 0;
  };
  enum class Phase { Whole, BeforeRegion, InRegion, AfterRegion };

  void split(std::size_t items_per_chunk, unsigned workers) {
    region_ = find_item_region(text_, items_per_chunk);
    if (!region_) return;
    placeholder_text_ = with_placeholder(text_, *region_);
    if (!placeholder_is_item(placeholder_text_, *region_)) return region_.reset();
    try {
      chunks_ = std::make_unique<ChunkParsers>(text_, *region_, workers);
    } catch (const std::system_error&) {  // no threads to be had: one parse, then
      return region_.reset();
    }
    libyaml_ = std::make_unique<LibyamlParser>(placeholder_text_.data(), placeholder_text_.size());
    phase_ = Phase::BeforeRegion;
  }

  // The next event as one parse of the whole text gives it; false after a syntax error.
  bool next_raw(RawEvent& raw) {
    while (phase_ == Phase::InRegion) {
      if (chunk_cursor_ < chunk_.size()) {
        raw = std::move(chunk_[chunk_cursor_++]);
        ++delivered_;
        return true;
      }
      if (next_chunk_ == region_->chunk_begins.size()) {
        phase_ = Phase::AfterRegion;
        break;
      }
      std::optional<std::vector<RawEvent>> events = chunks_->take(next_chunk_++);
      if (!events) return parse_whole_text_again() && next_raw(raw);
      chunk_ = std::move(*events);
      chunk_cursor_ = 0;
    }
    if (!next_from_libyaml(raw)) return false;
    if (phase_ == Phase::BeforeRegion && is_placeholder(raw, *region_)) {
      phase_ = Phase::InRegion;
      return next_raw(raw);
    }
    ++delivered_;
    return true;
  }

  bool next_from_libyaml(RawEvent& raw) {
    yaml_parser_t& parser = libyaml_->parser;
    yaml_event_t e;
    if (!yaml_parser_parse(&parser, &e)) {
      const std::string context = parser.context ? std::string(parser.context) + ": " : "";
      const yaml_mark_t& mark = parser.problem_mark;
      error(loc_of(mark, lines_before(mark)),
            "YAML syntax: " + context + (parser.problem ? parser.problem : "unknown problem"),
            true);
      return false;
    }
    raw = raw_event_of(e, lines_before(e.start_mark));
    yaml_event_delete(&e);
    return true;
  }

  // How many lines of the whole text the text being parsed leaves out before a mark:
  // past the placeholder's line, the region's other lines.
  int lines_before(const yaml_mark_t& mark) const {
    if (phase_ == Phase::Whole) return 0;
    return static_cast<int>(mark.line) + 1 > region_->first_line ? region_->lines - 1 : 0;
  }

  // A chunk did not parse on its own: one parse of the whole text, past the events
  // already given, finds out why (or that it was only unusual) and goes on from there.
  bool parse_whole_text_again() {
    fell_back_ = true;
    chunks_.reset();
    libyaml_ = std::make_unique<LibyamlParser>(text_.data(), text_.size());
    phase_ = Phase::Whole;
    RawEvent skipped;
    for (std::size_t i = 0; i < delivered_; ++i)
      if (!next_from_libyaml(skipped)) return false;
    return true;
  }

  void error(SourceLoc loc, std::string message, bool stops) {
    batch_->errors.push_back({batch_->events.size(), loc, std::move(message), stops});
    if (stops) finished_ = true, end_loc_ = loc;
  }

  void accept(RawEvent& raw) {
    ++written_;
    if (!finished_) end_loc_ = raw.loc;
    switch (raw.type) {
      case YAML_DOCUMENT_START_EVENT:
        if (document_seen_) {
          error(raw.loc, "a scene file holds one YAML document; this is a second one", false);
          finished_ = true;
        }
        document_seen_ = true;
        break;
      case YAML_STREAM_END_EVENT:
        finished_ = true;
        break;
      case YAML_MAPPING_START_EVENT:
      case YAML_SEQUENCE_START_EVENT:
        container_start(raw);
        break;
      case YAML_MAPPING_END_EVENT:
        --depth_;
        produce({YamlEventKind::MappingEnd, {}, false, raw.loc});
        break;
      case YAML_SEQUENCE_END_EVENT:
        --depth_;
        produce({YamlEventKind::SequenceEnd, {}, false, raw.loc});
        break;
      case YAML_SCALAR_EVENT:
        if (!raw.anchor.empty()) start_recording(raw.anchor);
        produce({YamlEventKind::Scalar, std::move(raw.value), raw.quoted, raw.loc});
        break;
      case YAML_ALIAS_EVENT:
        replay(raw.value, raw.loc);
        break;
      default:
        break;
    }
  }

  void container_start(const RawEvent& raw) {
    if (++depth_ > kMaxNesting) {
      // The loader reads nested values recursively: a bound keeps the stack safe.
      error(raw.loc, "values nested deeper than " + std::to_string(kMaxNesting) + " levels", true);
      return;
    }
    if (!raw.anchor.empty()) start_recording(raw.anchor);
    produce({raw.type == YAML_MAPPING_START_EVENT ? YamlEventKind::MappingStart
                                                  : YamlEventKind::SequenceStart,
             {},
             false,
             raw.loc});
  }

  void replay(const std::string& name, SourceLoc loc) {
    auto found = anchors_.find(name);
    if (found == anchors_.end()) {
      error(loc, "alias *" + name + " names no complete anchored value before it", false);
      produce({YamlEventKind::Scalar, {}, false, loc});
      return;
    }
    // Every repeated event is also copied into each recording open around the alias.
    const std::size_t cost = found->second.size() * (1 + recordings_.size());
    const std::size_t budget = std::max(kAliasFloor, kAliasRatio * written_);
    if (repeated_ + cost > budget) {
      // Nested anchors repeated a few times a level grow exponentially (a "billion
      // laughs"): refused before the work, even under a key the loader would skip.
      error(loc,
            "alias *" + name + " expands too far: the aliases would repeat more than " +
                std::to_string(budget) + " events (the limit is " + std::to_string(kAliasRatio) +
                " per event written before them, and at least " + std::to_string(kAliasFloor) + ")",
            true);
      return;
    }
    repeated_ += cost;
    // Located at the alias: a problem with the repeated value is then reported where it
    // is repeated, not a second time at the anchor.
    for (YamlEvent e : found->second) {
      e.loc = loc;
      produce(std::move(e));
    }
  }

  void produce(YamlEvent event) {
    for (auto it = recordings_.begin(); it != recordings_.end();) {
      it->events.push_back(event);
      if (is_container_start(event.kind)) ++it->depth;
      if (is_container_end(event.kind)) --it->depth;
      if (it->depth == 0) {
        anchors_[it->anchor] = std::move(it->events);
        it = recordings_.erase(it);
      } else {
        ++it;
      }
    }
    batch_->events.push_back(std::move(event));
  }

  void start_recording(const std::string& anchor) { recordings_.push_back({anchor, {}, 0}); }

  const std::string& text_;
  std::optional<ItemRegion> region_;
  std::string placeholder_text_;
  std::unique_ptr<LibyamlParser> libyaml_;  ///< over text_ or placeholder_text_
  Phase phase_ = Phase::Whole;
  std::unique_ptr<ChunkParsers> chunks_;
  std::vector<RawEvent> chunk_;
  std::size_t chunk_cursor_ = 0, next_chunk_ = 0;
  std::size_t delivered_ = 0;  ///< events given so far, as one parse of the whole text counts
  std::atomic<bool> fell_back_{false};
  YamlBatch* batch_ = nullptr;
  bool finished_ = false;
  SourceLoc end_loc_{1, 1};  ///< where the text ended, or the parse stopped
  int depth_ = 0;
  static constexpr int kMaxNesting = 256;
  bool document_seen_ = false;
  // The alias budget, as go-yaml has one: repeated events (and their copies into open
  // recordings) may reach kAliasRatio times the events written so far, or kAliasFloor.
  static constexpr std::size_t kAliasFloor = 100000, kAliasRatio = 10;
  std::size_t written_ = 0, repeated_ = 0;
  std::vector<Recording> recordings_;
  std::map<std::string, std::vector<YamlEvent>> anchors_;
};

YamlEvents::YamlEvents(std::string text, Diagnostics& diag, YamlThreads threads)
    : text_(std::move(text)), diag_(diag) {
  const unsigned limit = threads_allowed(threads.count);
  const bool ahead = text_.size() >= threads.from_bytes && limit > 1;
  // The reader and the thread ahead of it share a core with the chunks' workers.
  const unsigned workers = ahead ? std::min(4u, limit) : 0;
  parser_ = std::make_unique<Parser>(text_, threads.items_per_chunk, workers);
  try {
    if (ahead) ahead_ = std::thread([this] { produce_ahead(); });
  } catch (const std::system_error&) {
    // No thread to be had: the reader parses as it reads.
  }
}

YamlEvents::~YamlEvents() {
  if (!ahead_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  ahead_.join();
}

bool YamlEvents::chunked() const {
  return parser_->in_chunks();
}

bool YamlEvents::chunks_fell_back() const {
  return parser_->fell_back();
}

const YamlEvent& YamlEvents::peek() {
  return front();
}

YamlEvent YamlEvents::next() {
  const YamlEvent& e = front();
  if (&e == &end_ || e.kind == YamlEventKind::End) return e;  // End stays, with its place
  return std::move(batch_.events[cursor_++]);
}

// The event the reader is at, after reporting the errors met before it.
const YamlEvent& YamlEvents::front() {
  while (cursor_ == batch_.events.size() && !batch_.last) fill();
  for (; next_error_ < batch_.errors.size() && batch_.errors[next_error_].before <= cursor_;
       ++next_error_) {
    YamlBatch::Error& error = batch_.errors[next_error_];
    diag_.error(error.loc, std::move(error.message));
    failed_ = failed_ || error.stops;
  }
  return cursor_ < batch_.events.size() ? batch_.events[cursor_] : end_;
}

void YamlEvents::fill() {
  batch_ = ahead_.joinable() ? take_queued() : parser_->next_batch();
  cursor_ = 0;
  next_error_ = 0;
}

void YamlEvents::produce_ahead() {
  try {
    for (bool last = false; !last;) {
      YamlBatch batch = parser_->next_batch();
      last = batch.last;
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || queued_.size() < kBatchesAhead; });
      if (stop_) return;
      queued_.push_back(std::move(batch));
      lock.unlock();
      changed_.notify_all();
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    ahead_failure_ = std::current_exception();
    changed_.notify_all();
  }
}

YamlBatch YamlEvents::take_queued() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !queued_.empty() || ahead_failure_; });
  if (queued_.empty()) std::rethrow_exception(ahead_failure_);
  YamlBatch batch = std::move(queued_.front());
  queued_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return batch;
}

}  // namespace quatray
