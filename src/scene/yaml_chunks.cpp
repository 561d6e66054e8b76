#include "scene/yaml_chunks.hpp"

#include <cstdint>
#include <cstring>
#include <utility>

namespace quatray {

namespace {

std::string text_of(const yaml_char_t* s) {
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

/// One character of UTF-8 text at p (before end): its code point and length, or
/// length 0 if it is not well formed (cut short, overlong, a surrogate, too large).
std::pair<uint32_t, int> decode(const unsigned char* p, const unsigned char* end) {
  const unsigned c = *p;
  const int length = c < 0x80             ? 1
                     : (c & 0xE0) == 0xC0 ? 2
                     : (c & 0xF0) == 0xE0 ? 3
                     : (c & 0xF8) == 0xF0 ? 4
                                          : 0;
  if (length == 0 || end - p < length) return {0, 0};
  uint32_t value = length == 1 ? c : c & (0x7Fu >> length);
  for (int i = 1; i < length; ++i) {
    if ((p[i] & 0xC0) != 0x80) return {0, 0};
    value = value << 6 | (p[i] & 0x3F);
  }
  const uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (value < smallest[length] || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF)
    return {0, 0};
  return {value, length};
}

/// True if libyaml reads every character of the text without complaint and breaks
/// lines only at '\n' (alone or after '\r'). Its reader checks characters a whole
/// buffer (16 KB) ahead of the parse, so a bad one there fails a parse of the whole
/// text earlier than it would a chunk's; and it also breaks lines at a lone CR, NEL,
/// LS and PS, and reads UTF-16, where lines counted here would differ from its count.
/// Stricter than libyaml is safe: such a text is parsed in one go.
bool reads_plainly(const std::string& text) {
  if (text.rfind("\xFE\xFF", 0) == 0 || text.rfind("\xFF\xFE", 0) == 0) return false;
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const unsigned char* end = p + text.size();
  while (p < end) {
    if (*p >= 0x20 && *p < 0x7F) {  // the common case first
      ++p;
      continue;
    }
    if (*p == '\r' && (p + 1 == end || p[1] != '\n')) return false;
    const auto [value, length] = decode(p, end);
    const bool allowed = value == 0x09 || value == 0x0A || value == 0x0D ||
                         (value >= 0xA0 && value <= 0xD7FF && value != 0x2028 && value != 0x2029) ||
                         (value >= 0xE000 && value <= 0xFFFD) || value >= 0x10000;
    if (length == 0 || !allowed) return false;
    p += length;
  }
  return true;
}

/// A run of lines being measured: where it starts, its items' indent and lines.
struct Run {
  std::size_t begin = 0, end = 0;
  int first_line = 0, lines = 0, indent = -1;
  std::vector<std::size_t> items;
  std::vector<int> item_lines;
};

struct Line {
  std::size_t begin, next;  ///< next: just past its '\n'
  int indent;
  bool blank, item;
};

Line line_at(const std::string& text, std::size_t begin, std::size_t eol) {
  std::size_t i = begin;
  while (i < eol && text[i] == ' ') ++i;
  const bool blank = i == eol || (text[i] == '\r' && i + 1 == eol);
  const bool item = i + 1 < eol && text[i] == '-' && text[i + 1] == ' ';
  return {begin, eol + 1, static_cast<int>(i - begin), blank, item};
}

bool continues(const Run& run, const Line& line) {
  return run.indent >= 0 &&
         (line.blank || line.indent > run.indent || (line.indent == run.indent && line.item));
}

/// The run's items in chunks of items_per_chunk, but for the last ones (at least one
/// item), which stay in the text around the region: so that an item line follows
/// every chunk. What libyaml makes of the text after a block sequence can depend on
/// tokens further on (a key it must see the ':' of), so a chunk must not end there.
ItemRegion cut(const Run& run, std::size_t items_per_chunk) {
  ItemRegion region;
  const std::size_t chunks = (run.items.size() - 1) / items_per_chunk;
  const std::size_t kept = chunks * items_per_chunk;  // the first item left outside
  region.begin = run.begin, region.end = run.items[kept];
  region.first_line = run.first_line, region.lines = run.item_lines[kept] - run.first_line;
  region.indent = run.indent;
  for (std::size_t k = 0; k < kept; k += items_per_chunk) {
    region.chunk_begins.push_back(run.items[k]);
    region.chunk_first_lines.push_back(run.item_lines[k]);
  }
  return region;
}

}  // namespace

LibyamlParser::LibyamlParser(const char* data, std::size_t size) {
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(data), size);
}

SourceLoc loc_of(const yaml_mark_t& mark, int line_offset) {
  return {static_cast<int>(mark.line) + 1 + line_offset, static_cast<int>(mark.column) + 1};
}

RawEvent raw_event_of(const yaml_event_t& e, int line_offset) {
  RawEvent raw;
  raw.type = e.type;
  raw.loc = loc_of(e.start_mark, line_offset);
  switch (e.type) {
    case YAML_SCALAR_EVENT:
      raw.value.assign(reinterpret_cast<const char*>(e.data.scalar.value), e.data.scalar.length);
      raw.anchor = text_of(e.data.scalar.anchor);
      raw.quoted = e.data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
      break;
    case YAML_ALIAS_EVENT:
      raw.value = text_of(e.data.alias.anchor);
      break;
    case YAML_MAPPING_START_EVENT:
      raw.anchor = text_of(e.data.mapping_start.anchor);
      break;
    case YAML_SEQUENCE_START_EVENT:
      raw.anchor = text_of(e.data.sequence_start.anchor);
      break;
    default:
      break;
  }
  return raw;
}

std::optional<ItemRegion> find_item_region(const std::string& text, std::size_t items_per_chunk) {
  if (items_per_chunk == 0 || !reads_plainly(text)) return std::nullopt;
  Run best, run;
  auto close = [&] {
    if (run.items.size() > best.items.size()) best = run;
    run = Run{};
  };
  int number = 1;
  for (std::size_t begin = 0, eol; (eol = text.find('\n', begin)) != std::string::npos; ++number) {
    const Line line = line_at(text, begin, eol);
    if (!continues(run, line)) {
      close();
      if (line.item) run.begin = line.begin, run.first_line = number, run.indent = line.indent;
    }
    if (run.indent >= 0) {
      run.end = line.next, ++run.lines;
      if (line.item && line.indent == run.indent)
        run.items.push_back(line.begin), run.item_lines.push_back(number);
    }
    begin = line.next;
  }
  close();  // a last line without '\n' is never part of a run
  if (best.items.size() <= 2 * items_per_chunk || 2 * (best.end - best.begin) < text.size())
    return std::nullopt;
  return cut(best, items_per_chunk);
}

std::string with_placeholder(const std::string& text, const ItemRegion& region) {
  std::string result = text.substr(0, region.begin);
  result.append(static_cast<std::size_t>(region.indent), ' ');
  result += "- 0\n";
  result.append(text, region.end, std::string::npos);
  return result;
}

bool is_placeholder(const RawEvent& e, const ItemRegion& region) {
  return e.type == YAML_SCALAR_EVENT && !e.quoted && e.value == "0" &&
         e.loc.line == region.first_line && e.loc.column == region.indent + 3;
}

bool placeholder_is_item(const std::string& placeholder_text, const ItemRegion& region) {
  LibyamlParser libyaml(placeholder_text.data(), placeholder_text.size());
  bool found = false;
  for (bool more = true; more;) {
    yaml_event_t e;
    if (!yaml_parser_parse(&libyaml.parser, &e)) break;
    const RawEvent raw = raw_event_of(e);
    yaml_event_delete(&e);
    found = is_placeholder(raw, region);
    more = !found && raw.type != YAML_STREAM_END_EVENT && raw.loc.line <= region.first_line;
  }
  return found;
}

std::optional<std::vector<RawEvent>> parse_chunk(const std::string& text, const ItemRegion& region,
                                                 std::size_t i) {
  const std::size_t begin = region.chunk_begins[i];
  LibyamlParser libyaml(text.data() + begin, region.chunk_end(i) - begin);
  // An item line follows every chunk (see cut): the whole text's parse marks what the
  // chunk's end closes at that item's "-".
  const int next_line = i + 1 < region.chunk_begins.size() ? region.chunk_first_lines[i + 1]
                                                           : region.first_line + region.lines;
  const SourceLoc end_of_chunk{next_line, 1}, next_token{next_line, region.indent + 1};
  std::vector<RawEvent> events;
  events.reserve((region.chunk_end(i) - begin) / 5);  // node lines: an event per 6-7 bytes
  int depth = 0;                                      // 1 inside the root sequence
  bool root_seen = false, ok = false;
  for (;;) {
    yaml_event_t e;
    if (!yaml_parser_parse(&libyaml.parser, &e)) break;
    RawEvent raw = raw_event_of(e, region.chunk_first_lines[i] - 1);
    const bool block_sequence = e.type == YAML_SEQUENCE_START_EVENT &&
                                e.data.sequence_start.style == YAML_BLOCK_SEQUENCE_STYLE;
    yaml_event_delete(&e);
    if (raw.type == YAML_STREAM_END_EVENT) {
      ok = root_seen && depth == 0;
      break;
    }
    if (depth == 0) {
      // Outside the root only the wrappers may come: one document, one sequence.
      const bool wrapper = raw.type == YAML_STREAM_START_EVENT ||
                           (raw.type == YAML_DOCUMENT_START_EVENT && !root_seen) ||
                           (raw.type == YAML_DOCUMENT_END_EVENT && root_seen);
      const bool root = !root_seen && block_sequence && raw.anchor.empty() &&
                        raw.loc.line == region.chunk_first_lines[i] &&
                        raw.loc.column == region.indent + 1;
      if (!wrapper && !root) break;
      if (root) root_seen = true, depth = 1;
      continue;
    }
    if (raw.type == YAML_SEQUENCE_START_EVENT || raw.type == YAML_MAPPING_START_EVENT) ++depth;
    if (raw.type == YAML_SEQUENCE_END_EVENT || raw.type == YAML_MAPPING_END_EVENT) --depth;
    if (raw.loc.line == end_of_chunk.line && raw.loc.column == end_of_chunk.column)
      raw.loc = next_token;
    if (depth > 0) events.push_back(std::move(raw));
  }
  if (!ok) return std::nullopt;
  return events;
}

ChunkParsers::ChunkParsers(const std::string& text, const ItemRegion& region, unsigned threads)
    : text_(text), region_(region), ahead_(2 * static_cast<std::size_t>(threads)) {
  try {
    for (unsigned t = 0; t < threads; ++t) workers_.emplace_back([this] { work(); });
  } catch (...) {
    stop();
    throw;
  }
}

ChunkParsers::~ChunkParsers() {
  stop();
}

void ChunkParsers::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

std::optional<std::vector<RawEvent>> ChunkParsers::take(std::size_t i) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return parsed_.count(i) > 0; });
  std::optional<std::vector<RawEvent>> events = std::move(parsed_[i]);
  parsed_.erase(i);
  taken_ = i + 1;
  lock.unlock();
  changed_.notify_all();
  return events;
}

void ChunkParsers::work() {
  const std::size_t count = region_.chunk_begins.size();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || claimed_ == count || claimed_ < taken_ + ahead_; });
    if (stop_ || claimed_ == count) return;
    const std::size_t i = claimed_++;
    lock.unlock();
    std::optional<std::vector<RawEvent>> events;
    try {
      events = parse_chunk(text_, region_, i);
    } catch (...) {
      events.reset();  // out of memory, say: the whole text is parsed again in one go
    }
    lock.lock();
    parsed_[i] = std::move(events);
    changed_.notify_all();
  }
}

}  // namespace quatray
