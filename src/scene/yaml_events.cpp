#include "scene/yaml_events.hpp"

#include <map>

#include <yaml.h>

namespace quatray {

namespace {
SourceLoc loc_of(const yaml_mark_t& mark) {
  return {static_cast<int>(mark.line) + 1, static_cast<int>(mark.column) + 1};
}
bool is_container_start(YamlEventKind k) {
  return k == YamlEventKind::MappingStart || k == YamlEventKind::SequenceStart;
}
bool is_container_end(YamlEventKind k) {
  return k == YamlEventKind::MappingEnd || k == YamlEventKind::SequenceEnd;
}
std::string anchor_of(const yaml_char_t* a) {
  return a ? std::string(reinterpret_cast<const char*>(a)) : std::string();
}

constexpr std::size_t kBatchEvents = 2048;
constexpr std::size_t kBatchesAhead = 4;  // bounds the memory the second thread may fill
}  // namespace

// libyaml's parser and what replaying aliases needs; it never touches the
// diagnostics, so that it can run on another thread: errors travel in the batch.
class YamlEvents::Parser {
 public:
  explicit Parser(const std::string& text) {
    yaml_parser_initialize(&parser_);
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~Parser() { yaml_parser_delete(&parser_); }
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;

  YamlBatch next_batch() {
    YamlBatch batch;
    batch.events.reserve(kBatchEvents);
    batch_ = &batch;
    while (batch.events.size() < kBatchEvents) {
      if (finished_) {
        batch.events.push_back({});
        batch.last = true;
        break;
      }
      yaml_event_t raw;
      if (!parse_one(raw)) continue;
      yaml_event_delete(&raw);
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

  void error(SourceLoc loc, std::string message, bool stops) {
    batch_->errors.push_back({batch_->events.size(), loc, std::move(message), stops});
    if (stops) finished_ = true;
  }

  // Turns one libyaml event into ours; returns false when nothing is left to delete.
  bool parse_one(yaml_event_t& raw) {
    if (!yaml_parser_parse(&parser_, &raw)) {
      const std::string context = parser_.context ? std::string(parser_.context) + ": " : "";
      error(loc_of(parser_.problem_mark),
            "YAML syntax: " + context + (parser_.problem ? parser_.problem : "unknown problem"),
            true);
      return false;
    }
    const SourceLoc loc = loc_of(raw.start_mark);
    switch (raw.type) {
      case YAML_DOCUMENT_START_EVENT:
        if (document_seen_) {
          error(loc, "a scene file holds one YAML document; this is a second one", false);
          finished_ = true;
        }
        document_seen_ = true;
        break;
      case YAML_STREAM_END_EVENT:
        finished_ = true;
        break;
      case YAML_MAPPING_START_EVENT:
      case YAML_SEQUENCE_START_EVENT:
        container_start(raw, loc);
        break;
      case YAML_MAPPING_END_EVENT:
        --depth_;
        produce({YamlEventKind::MappingEnd, {}, false, loc});
        break;
      case YAML_SEQUENCE_END_EVENT:
        --depth_;
        produce({YamlEventKind::SequenceEnd, {}, false, loc});
        break;
      case YAML_SCALAR_EVENT: {
        const std::string anchor = anchor_of(raw.data.scalar.anchor);
        if (!anchor.empty()) start_recording(anchor);
        produce({YamlEventKind::Scalar,
                 std::string(reinterpret_cast<const char*>(raw.data.scalar.value),
                             raw.data.scalar.length),
                 raw.data.scalar.style != YAML_PLAIN_SCALAR_STYLE, loc});
        break;
      }
      case YAML_ALIAS_EVENT:
        replay(anchor_of(raw.data.alias.anchor), loc);
        break;
      default:
        break;
    }
    return true;
  }

  void container_start(const yaml_event_t& raw, SourceLoc loc) {
    if (++depth_ > kMaxNesting) {
      // The loader reads nested values recursively: a bound keeps the stack safe.
      error(loc, "values nested deeper than " + std::to_string(kMaxNesting) + " levels", true);
      return;
    }
    const bool mapping = raw.type == YAML_MAPPING_START_EVENT;
    const std::string anchor =
        anchor_of(mapping ? raw.data.mapping_start.anchor : raw.data.sequence_start.anchor);
    if (!anchor.empty()) start_recording(anchor);
    produce({mapping ? YamlEventKind::MappingStart : YamlEventKind::SequenceStart, {}, false, loc});
  }

  void replay(const std::string& name, SourceLoc loc) {
    auto found = anchors_.find(name);
    if (found == anchors_.end()) {
      error(loc, "alias *" + name + " names no complete anchored value before it", false);
      produce({YamlEventKind::Scalar, {}, false, loc});
      return;
    }
    for (const YamlEvent& e : found->second) produce(e);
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

  yaml_parser_t parser_{};
  YamlBatch* batch_ = nullptr;
  bool finished_ = false;
  int depth_ = 0;
  static constexpr int kMaxNesting = 256;
  bool document_seen_ = false;
  std::vector<Recording> recordings_;
  std::map<std::string, std::vector<YamlEvent>> anchors_;
};

YamlEvents::YamlEvents(std::string text, Diagnostics& diag, std::size_t threaded_from)
    : text_(std::move(text)), diag_(diag), parser_(std::make_unique<Parser>(text_)) {
  if (text_.size() >= threaded_from) ahead_ = std::thread([this] { produce_ahead(); });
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

const YamlEvent& YamlEvents::peek() {
  return front();
}

YamlEvent YamlEvents::next() {
  const YamlEvent& e = front();
  if (&e == &end_) return end_;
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
