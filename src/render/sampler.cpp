// Correlated multi-jittered sampling: A. Kensler, "Correlated Multi-Jittered
// Sampling", Pixar Technical Memo 13-01, 2013.
#include "render/sampler.hpp"

#include <algorithm>
#include <cmath>

namespace quatray {

namespace {

/// A hashed number in [0, 1) (Kensler's listing 4).
double hashed_unit(uint32_t i, uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5u;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795u;
  i ^= 0xdf6e307fu;
  i ^= i >> 17;
  i *= 1u | p >> 18;
  return i * (1.0 / 4294967296.0);
}

uint32_t pixel_pattern(int x, int y, uint32_t frame) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               frame * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return h;
}

constexpr uint32_t mask_covering(uint32_t l) {
  uint32_t w = l - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  return w;
}

/// A divisor known when compiling, with the interface of SamplePattern::Range: the
/// usual sample counts' patterns then fold to a few instructions.
template <uint32_t L>
struct FixedRange {
  static constexpr uint32_t mask = mask_covering(L);
  static constexpr uint32_t length() { return L; }
  static uint32_t remainder(uint32_t a) { return a % L; }
  static uint32_t quotient(uint32_t a) { return a / L; }
  static double divide(double x) { return x / L; }
};

/// A pseudo-random permutation of [0, l) chosen by p (Kensler's listing 3).
template <typename Range>
uint32_t permute(uint32_t i, const Range& range, uint32_t p) {
  const uint32_t w = range.mask;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= range.length());
  return range.remainder(i + p);
}

/// Kensler's listing 5 for `all` samples in `columns` x `rows` cells.
template <typename All, typename Columns, typename Rows>
glm::dvec2 offset_in(const All& all, const Columns& columns, const Rows& rows, uint32_t p,
                     uint32_t index) {
  const uint32_t s = permute(index, all, p * 0x51633e2du);
  const uint32_t sx = permute(columns.remainder(s), columns, p * 0x68bc21ebu);
  const uint32_t sy = permute(columns.quotient(s), rows, p * 0x02e5be93u);
  const double jx = hashed_unit(s, p * 0x967a889bu);
  const double jy = hashed_unit(s, p * 0x368cc8b7u);
  return {columns.divide(sx + rows.divide(sy + jx)), all.divide(s + jy)};
}

uint32_t columns_for(int count) {
  return std::max(1u, static_cast<uint32_t>(std::sqrt(static_cast<double>(count))));
}

}  // namespace

SamplePattern::Range::Range(uint32_t l)
    : divisor(l), mask(mask_covering(l)), power_of_two((l & (l - 1)) == 0), inverse(1.0 / l) {}

SamplePattern::SamplePattern(int count)
    : all_(static_cast<uint32_t>(std::max(count, 1))),
      columns_(columns_for(count)),
      rows_((all_.length() + columns_.length() - 1) / columns_.length()) {}

glm::dvec2 SamplePattern::offset(int x, int y, int index) const {
  if (all_.length() == 1) return {0.5, 0.5};
  const uint32_t p = pixel_pattern(x, y, 0), i = static_cast<uint32_t>(index);
  switch (all_.length()) {
    case 4:
      return offset_in(FixedRange<4>{}, FixedRange<2>{}, FixedRange<2>{}, p, i);
    case 16:
      return offset_in(FixedRange<16>{}, FixedRange<4>{}, FixedRange<4>{}, p, i);
    case 64:
      return offset_in(FixedRange<64>{}, FixedRange<8>{}, FixedRange<8>{}, p, i);
    default:
      return offset_in(all_, columns_, rows_, p, i);
  }
}

double SamplePattern::time(int x, int y, int index, uint32_t frame) const {
  if (all_.length() == 1) return 0.5;
  const uint32_t p = pixel_pattern(x, y, frame + 0x9e3779b9u);
  const uint32_t stratum = permute(static_cast<uint32_t>(index), all_, p * 0x2e5be93u);
  return all_.divide(stratum + hashed_unit(static_cast<uint32_t>(index), p * 0x68bc21ebu));
}

}  // namespace quatray
