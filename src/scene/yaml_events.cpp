#include "scene/yaml_events.hpp"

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
}  // namespace

YamlEvents::YamlEvents(std::string text, Diagnostics& diag) : text_(std::move(text)), diag_(diag) {
  yaml_parser_initialize(&parser_);
  yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text_.data()),
                               text_.size());
}

YamlEvents::~YamlEvents() {
  yaml_parser_delete(&parser_);
}

const YamlEvent& YamlEvents::peek() {
  if (ready_.empty()) fill();
  return ready_.front();
}

YamlEvent YamlEvents::next() {
  if (ready_.empty()) fill();
  YamlEvent e = std::move(ready_.front());
  ready_.pop_front();
  return e;
}

void YamlEvents::produce(YamlEvent event) {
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
  ready_.push_back(std::move(event));
}

void YamlEvents::start_recording(const std::string& anchor) {
  recordings_.push_back({anchor, {}, 0});
}

void YamlEvents::fill() {
  while (ready_.empty()) {
    if (finished_) {
      ready_.push_back({YamlEventKind::End, {}, false, {}});
      return;
    }
    yaml_event_t raw;
    if (!parse_one(raw)) continue;
    yaml_event_delete(&raw);
  }
}

// Turns one libyaml event into ours; returns false when nothing is left to delete.
bool YamlEvents::parse_one(yaml_event_t& raw) {
  if (!yaml_parser_parse(&parser_, &raw)) {
    const std::string context = parser_.context ? std::string(parser_.context) + ": " : "";
    diag_.error(
        loc_of(parser_.problem_mark),
        "YAML syntax: " + context + (parser_.problem ? parser_.problem : "unknown problem"));
    finished_ = failed_ = true;
    return false;
  }
  const SourceLoc loc = loc_of(raw.start_mark);
  auto anchor_of = [](const yaml_char_t* a) {
    return a ? std::string(reinterpret_cast<const char*>(a)) : std::string();
  };
  switch (raw.type) {
    case YAML_DOCUMENT_START_EVENT:
      if (document_seen_) {
        diag_.error(loc, "a scene file holds one YAML document; this is a second one");
        finished_ = true;
      }
      document_seen_ = true;
      break;
    case YAML_DOCUMENT_END_EVENT:
    case YAML_STREAM_END_EVENT:
      if (raw.type == YAML_STREAM_END_EVENT) finished_ = true;
      break;
    case YAML_MAPPING_START_EVENT:
    case YAML_SEQUENCE_START_EVENT: {
      if (++depth_ > kMaxNesting) {
        // The loader reads nested values recursively: a bound keeps the stack safe.
        diag_.error(loc, "values nested deeper than " + std::to_string(kMaxNesting) + " levels");
        finished_ = failed_ = true;
        break;
      }
      const bool mapping = raw.type == YAML_MAPPING_START_EVENT;
      const std::string anchor =
          anchor_of(mapping ? raw.data.mapping_start.anchor : raw.data.sequence_start.anchor);
      if (!anchor.empty()) start_recording(anchor);
      produce(
          {mapping ? YamlEventKind::MappingStart : YamlEventKind::SequenceStart, {}, false, loc});
      break;
    }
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
      YamlEvent e{
          YamlEventKind::Scalar,
          std::string(reinterpret_cast<const char*>(raw.data.scalar.value), raw.data.scalar.length),
          raw.data.scalar.style != YAML_PLAIN_SCALAR_STYLE, loc};
      produce(std::move(e));
      break;
    }
    case YAML_ALIAS_EVENT: {
      const std::string name = anchor_of(raw.data.alias.anchor);
      auto found = anchors_.find(name);
      if (found == anchors_.end()) {
        diag_.error(loc, "alias *" + name + " names no complete anchored value before it");
        produce({YamlEventKind::Scalar, {}, false, loc});
      } else {
        for (const YamlEvent& e : found->second) produce(e);
      }
      break;
    }
    default:
      break;
  }
  return true;
}

}  // namespace quatray
