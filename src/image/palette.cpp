#include "image/palette.hpp"

#include <algorithm>

namespace quatray {

namespace {

constexpr int kBits = 6;  // per channel in the histogram: 262 144 cells
constexpr int kShift = 8 - kBits;

uint32_t cell_of(const unsigned char* p) {
  return (uint32_t(p[0] >> kShift) << (2 * kBits)) | (uint32_t(p[1] >> kShift) << kBits) |
         uint32_t(p[2] >> kShift);
}

/// The pixels of one histogram cell.
struct Cell {
  uint32_t key;
  uint32_t count = 0;
  uint64_t sum[3] = {0, 0, 0};
  int channel(int c) const { return int(key >> ((2 - c) * kBits)) & ((1 << kBits) - 1); }
};

/// A box of cells [begin, end) in the cell list.
struct Box {
  std::size_t begin, end;
  uint64_t count;
  int longest;  ///< channel with the widest range
  int range;
};

Box make_box(const std::vector<Cell>& cells, std::size_t begin, std::size_t end) {
  int low[3] = {255, 255, 255}, high[3] = {0, 0, 0};
  uint64_t count = 0;
  for (std::size_t i = begin; i < end; ++i) {
    count += cells[i].count;
    for (int c = 0; c < 3; ++c)
      low[c] = std::min(low[c], cells[i].channel(c)),
      high[c] = std::max(high[c], cells[i].channel(c));
  }
  int longest = 0;
  for (int c = 1; c < 3; ++c)
    if (high[c] - low[c] > high[longest] - low[longest]) longest = c;
  return {begin, end, count, longest, high[longest] - low[longest]};
}

/// Splits the box at the pixel-weighted median of its longest channel.
std::pair<Box, Box> split(std::vector<Cell>& cells, const Box& box) {
  const int c = box.longest;
  std::sort(cells.begin() + long(box.begin), cells.begin() + long(box.end),
            [c](const Cell& a, const Cell& b) { return a.channel(c) < b.channel(c); });
  uint64_t seen = 0;
  std::size_t cut = box.begin + 1;
  for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
    seen += cells[i].count;
    cut = i + 1;
    if (2 * seen >= box.count) break;
  }
  return {make_box(cells, box.begin, cut), make_box(cells, cut, box.end)};
}

}  // namespace

PalettedImage quantize(const std::vector<unsigned char>& rgb, int max_colors) {
  const std::size_t pixels = rgb.size() / 3;
  std::vector<int32_t> cell_index(std::size_t(1) << (3 * kBits), -1);
  std::vector<Cell> cells;
  for (std::size_t p = 0; p < pixels; ++p) {
    const uint32_t key = cell_of(&rgb[3 * p]);
    if (cell_index[key] < 0) {
      cell_index[key] = int32_t(cells.size());
      cells.push_back(Cell{key});
    }
    Cell& cell = cells[std::size_t(cell_index[key])];
    ++cell.count;
    for (int c = 0; c < 3; ++c) cell.sum[c] += rgb[3 * p + c];
  }
  std::vector<Box> boxes;
  if (!cells.empty()) boxes.push_back(make_box(cells, 0, cells.size()));
  while (!boxes.empty() && int(boxes.size()) < max_colors) {
    // Split where it helps most: many pixels over a wide range of one channel.
    auto worst = std::max_element(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
      return a.count * uint64_t(a.range) < b.count * uint64_t(b.range);
    });
    if (worst->range == 0 || worst->end - worst->begin < 2) break;
    const auto [left, right] = split(cells, *worst);
    *worst = left;
    boxes.push_back(right);
  }
  PalettedImage out;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    uint64_t sum[3] = {0, 0, 0}, count = 0;
    for (std::size_t i = boxes[b].begin; i < boxes[b].end; ++i) {
      for (int c = 0; c < 3; ++c) sum[c] += cells[i].sum[c];
      count += cells[i].count;
      cell_index[cells[i].key] = int32_t(b);  // now: the cell's palette entry
    }
    out.palette.push_back({uint8_t((sum[0] + count / 2) / count),
                           uint8_t((sum[1] + count / 2) / count),
                           uint8_t((sum[2] + count / 2) / count)});
  }
  out.indices.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p)
    out.indices[p] = uint8_t(cell_index[cell_of(&rgb[3 * p])]);
  return out;
}

}  // namespace quatray
