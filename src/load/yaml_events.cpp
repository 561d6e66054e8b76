#include "load/yaml_events.hpp"

#include <cctype>
#include <cstdio>

#include <algorithm>

#include <yaml.h>

namespace quatray {

namespace {
SourceLoc loc_of(const yaml_mark_t& mark) {
  return {static_cast<int>(mark.line) + 1, static_cast<int>(mark.column) + 1};
}
std::string text_of(const yaml_char_t* s) {
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}
bool is_container_start(YamlEventKind k) {
  return k == YamlEventKind::MappingStart || k == YamlEventKind::SequenceStart;
}
bool is_container_end(YamlEventKind k) {
  return k == YamlEventKind::MappingEnd || k == YamlEventKind::SequenceEnd;
}
}  // namespace

struct YamlEvents::Libyaml {
  yaml_parser_t parser{};
  explicit Libyaml(const std::string& text) {
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~Libyaml() { yaml_parser_delete(&parser); }
};

YamlEvents::YamlEvents(std::string text, Diagnostics& diag)
    : text_(std::move(text)), diag_(diag), libyaml_(std::make_unique<Libyaml>(text_)) {}

YamlEvents::~YamlEvents() = default;

const YamlEvent& YamlEvents::peek() {
  if (ready_.empty()) fill();
  return ready_.front();
}

YamlEvent YamlEvents::next() {
  if (ready_.empty()) fill();
  if (ready_.front().kind == YamlEventKind::End) return ready_.front();  // End stays
  YamlEvent e = std::move(ready_.front());
  ready_.pop_front();
  return e;
}

void YamlEvents::fill() {
  while (ready_.empty()) {
    if (finished_) {
      // Located where the text stopped, for "..., got the end of the file".
      ready_.push_back({YamlEventKind::End, {}, false, end_loc_});
      return;
    }
    parse_one();
  }
}

// Turns one libyaml event into ours (none, one, or an alias's many).
void YamlEvents::parse_one() {
  yaml_parser_t& parser = libyaml_->parser;
  yaml_event_t raw;
  if (!yaml_parser_parse(&parser, &raw)) {
    // What the loader read of an unclosed flow collection is the error's doing.
    for (auto it = open_.rbegin(); it != open_.rend(); ++it)
      if (*it) {
        diag_.drop_from(**it);
        break;
      }
    const std::string context = parser.context ? std::string(parser.context) + ": " : "";
    error(loc_of(parser.problem_mark),
          "YAML syntax: " + context + (parser.problem ? parser.problem : "unknown problem"), true);
    return;
  }
  const SourceLoc loc = loc_of(raw.start_mark);
  ++written_;
  end_loc_ = loc;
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
    case YAML_SEQUENCE_START_EVENT: {
      const bool mapping = raw.type == YAML_MAPPING_START_EVENT;
      const bool flow = mapping ? raw.data.mapping_start.style == YAML_FLOW_MAPPING_STYLE
                                : raw.data.sequence_start.style == YAML_FLOW_SEQUENCE_STYLE;
      open_.push_back(flow ? std::optional<SourceLoc>(loc) : std::nullopt);
      container_start(
          mapping ? YamlEventKind::MappingStart : YamlEventKind::SequenceStart,
          text_of(mapping ? raw.data.mapping_start.anchor : raw.data.sequence_start.anchor), loc);
      break;
    }
    case YAML_MAPPING_END_EVENT:
    case YAML_SEQUENCE_END_EVENT:
      --depth_;
      if (!open_.empty()) open_.pop_back();
      produce({raw.type == YAML_MAPPING_END_EVENT ? YamlEventKind::MappingEnd
                                                  : YamlEventKind::SequenceEnd,
               {},
               false,
               loc});
      break;
    case YAML_SCALAR_EVENT: {
      const std::string anchor = text_of(raw.data.scalar.anchor);
      if (!anchor.empty()) recordings_.push_back({anchor, {}, 0});
      std::string value(reinterpret_cast<const char*>(raw.data.scalar.value),
                        raw.data.scalar.length);
      if (params_ && value[0] == '$' && is_parameter_name(value.substr(1)))
        substitute(value, loc);
      else
        produce({YamlEventKind::Scalar, std::move(value),
                 raw.data.scalar.style != YAML_PLAIN_SCALAR_STYLE, loc});
      break;
    }
    case YAML_ALIAS_EVENT:
      replay(text_of(raw.data.alias.anchor), loc);
      break;
    default:
      break;
  }
  yaml_event_delete(&raw);
}

void YamlEvents::container_start(YamlEventKind kind, const std::string& anchor, SourceLoc loc) {
  if (++depth_ > kMaxNesting) {
    // The loader reads nested values recursively: a bound keeps the stack safe.
    error(loc, "values nested deeper than " + std::to_string(kMaxNesting) + " levels", true);
    return;
  }
  if (!anchor.empty()) recordings_.push_back({anchor, {}, 0});
  produce({kind, {}, false, loc});
}

void YamlEvents::replay(const std::string& name, SourceLoc loc) {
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

bool is_parameter_name(const std::string& s) {
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (s.empty() || !letter(s[0])) return false;
  for (char c : s)
    if (!letter(c) && !std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

void YamlEvents::set_parameters(const std::vector<Param>* params) {
  params_ = params;
  param_index_.clear();
  if (params)
    for (std::size_t i = 0; i < params->size(); ++i) param_index_.emplace((*params)[i].name, i);
}

void YamlEvents::substitute(const std::string& reference, SourceLoc loc) {
  if (const auto found = param_index_.find(reference.substr(1)); found != param_index_.end()) {
    const Param& p = (*params_)[found->second];
    if (p.vector) produce({YamlEventKind::SequenceStart, {}, false, loc});
    for (double v : p.value) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v);
      produce({YamlEventKind::Scalar, text, false, loc});
    }
    if (p.vector) produce({YamlEventKind::SequenceEnd, {}, false, loc});
    return;
  }
  std::vector<std::string> names;
  for (const Param& p : *params_) names.push_back("$" + p.name);
  const std::string guess = did_you_mean(reference, names);
  error(loc,
        "unknown parameter " + in_quotes(reference) +
            (guess.empty() ? " (the scene's params: declares no such name)" : guess),
        false);
  produce({YamlEventKind::Scalar, reference, false, loc, /*reported=*/true});
}

// Reported now: the reader is at the event after it (fill() runs only once the events
// before it were read).
void YamlEvents::error(SourceLoc loc, std::string message, bool stops) {
  diag_.error(loc, std::move(message));
  if (stops) finished_ = failed_ = true, end_loc_ = loc, diag_.stop();
}

}  // namespace quatray
