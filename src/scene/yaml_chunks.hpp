#pragma once
// Parsing a large YAML text's longest block sequence in pieces, on several threads.
//
// A generated scene is mostly one block sequence written item by item ("nodes:" and
// 100 000 lines "  - {...}"). libyaml reads it at about 40 MB/s, one thread. Here that
// sequence's lines are cut into chunks at item lines, and each chunk is parsed on its
// own as a document whose root is that sequence; the sequence's last items stay in the
// text around it, so that an item line follows every chunk. Why the events are the
// same as one parse of the whole text gives:
//  - the region holds only lines indented at least as deep as its items, and its lines
//    at the items' depth all start "- ", so no line in it can close anything opened
//    before it, and every "- " at that depth continues the same sequence;
//  - its first line is an item of a block sequence in the whole text: checked by
//    parsing the text with the region replaced by one item "- 0" and finding that
//    scalar where it must be (a block scalar, a quoted one or a flow collection open
//    before the region would swallow it);
//  - a chunk that parses without error ends with nothing open that a following item
//    line would not close too (an open flow collection or quoted scalar, or a key
//    still waiting for its ':', is an error at the end of a chunk), so the next
//    chunk's first line is an item as well;
//  - what a chunk's end closes, libyaml marks at the chunk's end; the whole text's
//    parse marks it at the next item's "-", so those marks are moved there;
//  - libyaml's reader checks characters a buffer (16 KB) ahead of the parse, so a
//    text with a character it refuses anywhere is never cut.
// Any doubt (an unusual line break or character, UTF-16, a chunk that does not parse)
// falls back to one parse of the whole text, which reports errors exactly; see
// yaml_events.cpp.

#include <condition_variable>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <yaml.h>

#include "scene/scene.hpp"

namespace quatray {

/// One libyaml event as the stream layer needs it (yaml_events.cpp).
struct RawEvent {
  yaml_event_type_t type = YAML_NO_EVENT;
  SourceLoc loc;       ///< 1-based, in the whole text
  std::string value;   ///< a scalar's text, or the anchor an alias names
  std::string anchor;  ///< on a scalar, mapping or sequence ("" if none)
  bool quoted = false;
};

/// libyaml's parser over a text, deleted with it.
struct LibyamlParser {
  yaml_parser_t parser{};
  LibyamlParser(const char* data, std::size_t size);
  ~LibyamlParser() { yaml_parser_delete(&parser); }
  LibyamlParser(const LibyamlParser&) = delete;
  LibyamlParser& operator=(const LibyamlParser&) = delete;
};

/// A libyaml mark (0-based) as a place in the whole text, its line moved down by
/// `line_offset`.
SourceLoc loc_of(const yaml_mark_t& mark, int line_offset = 0);

/// The event as a RawEvent, its line moved down by `line_offset`.
RawEvent raw_event_of(const yaml_event_t& event, int line_offset = 0);

/// A run of whole lines holding one block sequence's items, cut into chunks.
struct ItemRegion {
  std::size_t begin = 0, end = 0;  ///< bytes of the text
  int first_line = 0;              ///< 1-based line of `begin`
  int lines = 0;
  int indent = 0;                         ///< column of the items' "-", 0-based
  std::vector<std::size_t> chunk_begins;  ///< bytes; chunk i ends where i + 1 begins
  std::vector<int> chunk_first_lines;
  std::size_t chunk_end(std::size_t i) const {
    return i + 1 < chunk_begins.size() ? chunk_begins[i + 1] : end;
  }
};

/// The text's longest run of item lines, if it is worth cutting (at least two chunks of
/// `items_per_chunk` items and one more item, and half the text) and libyaml reads the
/// text's characters and line breaks as plainly as the cut counts them.
std::optional<ItemRegion> find_item_region(const std::string& text, std::size_t items_per_chunk);

/// The text with the region replaced by the single line "<indent>- 0".
std::string with_placeholder(const std::string& text, const ItemRegion& region);

/// True if in `placeholder_text` the placeholder is an item of a block sequence.
bool placeholder_is_item(const std::string& placeholder_text, const ItemRegion& region);

/// True if `event` (of the placeholder text's parse) is the placeholder item itself.
bool is_placeholder(const RawEvent& event, const ItemRegion& region);

/// Chunk i's items' events, or nothing if the chunk does not parse on its own as one
/// block sequence at the region's indent.
std::optional<std::vector<RawEvent>> parse_chunk(const std::string& text, const ItemRegion& region,
                                                 std::size_t i);

/// Parses a region's chunks on worker threads, a few ahead of the one the reader takes
/// (so memory stays bounded); chunks are taken in order.
class ChunkParsers {
 public:
  ChunkParsers(const std::string& text, const ItemRegion& region, unsigned threads);
  ~ChunkParsers();
  ChunkParsers(const ChunkParsers&) = delete;
  ChunkParsers& operator=(const ChunkParsers&) = delete;

  /// parse_chunk(text, region, i), waiting for it if need be.
  std::optional<std::vector<RawEvent>> take(std::size_t i);

 private:
  void work();
  void stop();

  const std::string& text_;
  const ItemRegion& region_;
  const std::size_t ahead_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t claimed_ = 0, taken_ = 0;
  std::map<std::size_t, std::optional<std::vector<RawEvent>>> parsed_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace quatray
